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
    trajectory DIR     DIR/scene.json whose body moves along the TUM trajectory DIR/track.png,
                       DIR/track.glb a hard link to it, DIR/here -> . (a linked folder); and
                       DIR/frames.json whose trajectory is DIR/out/frame_0001.png
    gltf_buffer DIR    DIR/scene.json whose mesh DIR/mesh.gltf keeps its buffer in DIR/buffer.glb
    design DIR INPUT   DIR/chain-1.urdf, a copy of the design input INPUT
    golden DIR         DIR/suite/manifest.txt with one entry (DIR/suite/cube.json, frame 0), its
                       golden DIR/suite/cube/frame_0000.png, and DIR/out/cube -> DIR/suite/cube
    dirs_report DIR    DIR/expected/f0.png, DIR/actual/f0.png (different), DIR/rep/images ->
                       DIR/actual
"""
import json
import os
import struct
import shutil
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
GOOD = os.path.join(HERE, "diff", "good")
TRIANGLE_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
TUM_ROWS = "0 0 0 0 0 0 0 1\n1 1 0 0 0 0 0 1\n"
SMALL_OUTPUT = {"width": 32, "height": 24, "frames": 3, "samples": 1}
# A triangle as glTF 2.0: three float positions (36 bytes) in an external buffer.
TRIANGLE_POSITIONS = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
TRIANGLE_GLTF = {
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "buffers": [{"uri": "buffer.glb", "byteLength": 36}]}


def trajectory_scene(track):
    return json.dumps({"output": SMALL_OUTPUT, "bodies": [
        {"name": "box", "mesh": {"primitive": "cube"},
         "motion": {"type": "trajectory", "file": track, "format": "tum"}}]})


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
    elif kind == "trajectory":
        write(os.path.join(out, "track.png"), TUM_ROWS)
        os.link(os.path.join(out, "track.png"), os.path.join(out, "track.glb"))
        os.symlink(".", os.path.join(out, "here"))
        write(os.path.join(out, "scene.json"), trajectory_scene("track.png"))
        write(os.path.join(out, "out", "frame_0001.png"), TUM_ROWS)
        write(os.path.join(out, "frames.json"), trajectory_scene("out/frame_0001.png"))
    elif kind == "gltf_buffer":
        with open(os.path.join(out, "buffer.glb"), "wb") as f:
            f.write(TRIANGLE_POSITIONS)
        write(os.path.join(out, "mesh.gltf"), json.dumps(TRIANGLE_GLTF))
        write(os.path.join(out, "scene.json"), json.dumps({
            "output": SMALL_OUTPUT, "bodies": [{"name": "triangle", "mesh": {"file": "mesh.gltf"}}]}))
    elif kind == "design":
        shutil.copyfile(scene, os.path.join(out, "chain-1.urdf"))
    elif kind == "golden":
        write(os.path.join(out, "suite", "cube.json"), json.dumps({
            "output": SMALL_OUTPUT, "bodies": [{"name": "cube", "mesh": {"primitive": "cube"}}]}))
        write(os.path.join(out, "suite", "manifest.txt"), "cube.json 0\n")
        os.makedirs(os.path.join(out, "suite", "cube"))
        shutil.copyfile(os.path.join(GOOD, "reference.png"),
                        os.path.join(out, "suite", "cube", "frame_0000.png"))
        os.makedirs(os.path.join(out, "out"))
        os.symlink(os.path.join(out, "suite", "cube"), os.path.join(out, "out", "cube"))
    elif kind == "dirs_report":
        for folder, image in (("expected", "reference.png"), ("actual", "different.png")):
            os.makedirs(os.path.join(out, folder))
            shutil.copyfile(os.path.join(GOOD, image), os.path.join(out, folder, "f0.png"))
        os.makedirs(os.path.join(out, "rep"))
        os.symlink(os.path.join(out, "actual"), os.path.join(out, "rep", "images"))
    else:
        sys.exit(f"make_file_cases.py: unknown kind {kind!r}")


if __name__ == "__main__":
    if len(sys.argv) in (3, 4):
        make(*sys.argv[1:])
    else:
        sys.exit(__doc__)
