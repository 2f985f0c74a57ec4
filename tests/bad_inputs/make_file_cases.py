#!/usr/bin/env python3
"""What the output/ cases and the output cases of diff/ need at test time, made in DIR.

    make_file_cases.py KIND DIR [SCENE]

Symbolic links, FIFOs and files that an output must not replace cannot be committed (or must not
lie in the source tree, where a regression would overwrite them), so a case's `setup` line
(tests/bad_inputs/README.md) makes them in {gen}:

    paths DIR          DIR/file (a regular file), DIR/dangling -> DIR/nowhere, DIR/fifo
    scene DIR SCENE    DIR/scene.json, a copy of SCENE
    frame_mesh DIR     DIR/scene.json whose body's mesh file is DIR/out/frame_0001.png (an OBJ),
                       and DIR/link.png -> out/frame_0001.png
    pair DIR           DIR/a.png and DIR/b.png (diff/good/reference.png, different.png), and
                       DIR/link_b.png -> b.png
    dirs_dangling DIR  DIR/expected/f0.png, f1.png; DIR/actual/f0.png, and f1.png -> nowhere
    dirs_fifo DIR      as dirs_dangling, with DIR/actual/f1.png a FIFO
    dirs_fifo_control_name DIR
                       as dirs_fifo, the frame named "f\\n\\x1b[2J1.png" (a newline and the ESC
                       sequence that clears a terminal): a frame name is data, escaped in messages
"""
import json
import os
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
GOOD = os.path.join(HERE, "diff", "good")
TRIANGLE_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def frame_dirs(out, second="f1.png"):
    """expected/ with two frames, actual/ with the first one (different); `second` is the case's."""
    for name in ("f0.png", second):
        os.makedirs(os.path.join(out, "expected"), exist_ok=True)
        shutil.copyfile(os.path.join(GOOD, "reference.png"), os.path.join(out, "expected", name))
    os.makedirs(os.path.join(out, "actual"), exist_ok=True)
    shutil.copyfile(os.path.join(GOOD, "different.png"), os.path.join(out, "actual", "f0.png"))
    return os.path.join(out, "actual", second)


def make(kind, out, scene=None):
    os.makedirs(out, exist_ok=True)
    if kind == "paths":
        write(os.path.join(out, "file"), "not a directory\n")
        os.symlink(os.path.join(out, "nowhere"), os.path.join(out, "dangling"))
        os.mkfifo(os.path.join(out, "fifo"))
    elif kind == "scene":
        shutil.copyfile(scene, os.path.join(out, "scene.json"))
    elif kind == "frame_mesh":
        write(os.path.join(out, "out", "frame_0001.png"), TRIANGLE_OBJ)
        os.symlink(os.path.join("out", "frame_0001.png"), os.path.join(out, "link.png"))
        write(os.path.join(out, "scene.json"), json.dumps({
            "output": {"width": 32, "height": 24, "frames": 3, "samples": 1},
            "bodies": [{"name": "triangle", "mesh": {"file": "out/frame_0001.png"}}]}))
    elif kind == "pair":
        shutil.copyfile(os.path.join(GOOD, "reference.png"), os.path.join(out, "a.png"))
        shutil.copyfile(os.path.join(GOOD, "different.png"), os.path.join(out, "b.png"))
        os.symlink("b.png", os.path.join(out, "link_b.png"))
    elif kind == "dirs_dangling":
        os.symlink(os.path.join(out, "nowhere"), frame_dirs(out))
    elif kind == "dirs_fifo":
        os.mkfifo(frame_dirs(out))
    elif kind == "dirs_fifo_control_name":
        os.mkfifo(frame_dirs(out, "f\n\x1b[2J1.png"))
    else:
        sys.exit(f"make_file_cases.py: unknown kind {kind!r}")


if __name__ == "__main__":
    if len(sys.argv) in (3, 4):
        make(*sys.argv[1:])
    else:
        sys.exit(__doc__)
