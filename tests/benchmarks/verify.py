#!/usr/bin/python3
"""`dqanim verify` of 10^4 frames, without rendering them.

    /usr/bin/python3 tests/benchmarks/verify.py [--build build/default] [--frames 10000]
                     [--size 640x480] [--rounds 5] [--keep DIR]

Builds the folder once with the shipped commands: `dqanim render` of ten frames of the helix
cube stretched to --frames frames, the ten files copied under every other frame's name (the
bytes of real frames, in files of their own), then `dqanim render --resume`, which renders
nothing and records each frame's SHA-256 (the render job's records, preview/frame_records.hpp).
Then times whole `dqanim verify DIR` processes, exec to exit, and prints the median and the
range with the frames' total bytes and the load average. The folder's files are in the page
cache after the first round, as they are when verify follows a render; the first round is
printed apart (colder).
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "default"))
    parser.add_argument("--frames", type=int, default=10000)
    parser.add_argument("--size", default="640x480")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--keep", help="build the folder here and leave it")
    args = parser.parse_args()
    dqanim = os.path.join(args.build, "tools", "dqanim")
    work = args.keep or tempfile.mkdtemp(prefix="dqanim-verify-")
    os.makedirs(work, exist_ok=True)
    try:
        out = build_folder(dqanim, work, args)
        total = sum(os.path.getsize(os.path.join(out, n)) for n in os.listdir(out)
                    if n.startswith("frame_"))
        times = []
        for _ in range(args.rounds + 1):
            t0 = time.perf_counter()
            r = subprocess.run([dqanim, "verify", out], capture_output=True, text=True)
            times.append(time.perf_counter() - t0)
            if r.returncode != 0:
                sys.exit(f"verify failed ({r.returncode}): {r.stdout}{r.stderr}")
        warm = times[1:]
        print(f"verify of {args.frames} frames ({args.size}, {total / 1e6:.1f} MB of PNG): "
              f"median {statistics.median(warm):.3f} s, range {min(warm):.3f}-{max(warm):.3f} s "
              f"over {len(warm)} rounds; first round {times[0]:.3f} s")
        print("load average: " + " ".join(f"{x:.2f}" for x in os.getloadavg()) +
              f" ({os.cpu_count()} cores)")
        print(r.stdout.strip())
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)


def build_folder(dqanim, work, args):
    """The scene of --frames frames and its folder, recorded; the folder's path."""
    with open(os.path.join(ROOT, "scenes", "helix_cube.json")) as f:
        text = f.read()
    text = re.sub(r'"frames": 120', f'"frames": {args.frames}', text)
    text = re.sub(r'"\$schema"[^\n]*\n', "", text)
    scene = os.path.join(work, "helix_long.json")
    with open(scene, "w") as f:
        f.write(text)
    out = os.path.join(work, "frames")
    common = [dqanim, "render", scene, "-o", out, "--size", args.size, "--samples", "1", "-q"]
    if os.path.exists(os.path.join(out, ".dqanim-render")):
        return out  # --keep of an earlier run
    subprocess.run(common + ["--frames", "0:9"], check=True)
    names = sorted(n for n in os.listdir(out) if n.startswith("frame_"))
    digits = len(names[0]) - len("frame_.png")
    for i in range(10, args.frames):
        shutil.copyfile(os.path.join(out, names[i % 10]),
                        os.path.join(out, f"frame_{i:0{digits}d}.png"))
    t0 = time.perf_counter()
    subprocess.run(common + ["--resume"], check=True)
    print(f"folder built; --resume decoded and recorded {args.frames} frames in "
          f"{time.perf_counter() - t0:.1f} s")
    return out


if __name__ == "__main__":
    main()
