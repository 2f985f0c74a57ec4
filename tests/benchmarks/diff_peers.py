#!/usr/bin/env python3
"""`dqanim diff` against its peers on one 1920×1080 pair, side by side in one run.

    python3 tests/benchmarks/diff_peers.py [--build build/default] [--runs 9] [--pair A.png B.png]

Renders two frames of scenes/helix_cube.json at 1920×1080 (frames 0 and 3: bodies moved, every
edge anti-aliased) with the built dqanim, unless --pair gives the images, then times whole
comparisons, process start and PNG decoding included, each tool with threshold 0.1 and
anti-aliasing detection on (the same question asked of each):

    dqanim yiq      dqanim diff A B --metric yiq --ignore-aa          (pixelmatch's count)
    pixelmatch      node pixelmatch/bin/pixelmatch A B '' 0.1 false   (pngjs decoding, pixelmatch 7.2)
    odiff           @odiff/linux-x64/odiff A B --threshold 0.1 --antialiasing  (the native binary)
    odiff-bin       node_modules/.bin/odiff, the same through odiff-bin's node launcher (what
                    `npx odiff` runs)

and, for reference, dqanim's other metrics (delta, ssim). The tools run round-robin (one run of
each, then the next round) so that a load change on the machine touches all of them alike; the
medians, the ranges and the ratios peer / dqanim yiq are printed. The peers come from
BUILD/npm/node_modules (tools/install-npm-peers.sh); a missing peer is reported and skipped.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def render_pair(dqanim, out_dir):
    """Frames 0 and 3 of the helix cube at 1920×1080, as PNG files in out_dir."""
    frames = os.path.join(out_dir, "frames")
    subprocess.run([dqanim, "render", os.path.join(ROOT, "scenes", "helix_cube.json"),
                    "--size", "1920x1080", "--frames", "0:3", "-o", frames],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    names = sorted(n for n in os.listdir(frames) if n.endswith(".png"))
    return os.path.join(frames, names[0]), os.path.join(frames, names[-1])


def time_once(command):
    start = time.perf_counter()
    run = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    elapsed = time.perf_counter() - start
    return elapsed, run


def measure(tools, runs, a, b):
    """Times every tool `runs` times, round-robin, and prints the table."""
    times = {name: [] for name, _ in tools}
    outputs = {}
    for name, command in tools:  # one warm-up run each (page cache, node's compile cache)
        _, run = time_once(command)
        outputs[name] = (run.stdout + run.stderr).decode(errors="replace").strip()
    for _ in range(runs):
        for name, command in tools:
            elapsed, _ = time_once(command)
            times[name].append(elapsed)

    print(f"pair: {a} vs {b}; {runs} runs each, round-robin; {os.cpu_count()} CPUs")
    reference = statistics.median(times["dqanim yiq"])
    print(f"{'tool':<14} {'median ms':>10} {'min–max ms':>16} {'× dqanim yiq':>13}")
    for name, _ in tools:
        t = times[name]
        median = statistics.median(t)
        print(f"{name:<14} {1000 * median:>10.1f} {1000 * min(t):>7.1f}–{1000 * max(t):<8.1f}"
              f" {median / reference:>12.2f}")
    print("what each reported (the counts of the yiq tools should agree with pixelmatch's):")
    for name, text in outputs.items():
        lines = [line for line in text.splitlines() if "pixels" in line]
        if lines:
            print(f"  {name}: {lines[0]}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "default"))
    parser.add_argument("--runs", type=int, default=9)
    parser.add_argument("--pair", nargs=2, metavar=("A.png", "B.png"))
    parser.add_argument("--rounds", type=int, default=1,
                        help="repeat the whole measurement, printing each table")
    args = parser.parse_args()

    dqanim = os.path.join(args.build, "tools", "dqanim")
    modules = os.path.join(args.build, "npm", "node_modules")
    scratch = tempfile.mkdtemp(prefix="dqanim-diff-peers-")
    try:
        a, b = args.pair if args.pair else render_pair(dqanim, scratch)
        tools = [
            ("dqanim yiq", [dqanim, "diff", a, b, "--metric", "yiq", "--ignore-aa"]),
            ("dqanim yiq AA", [dqanim, "diff", a, b, "--metric", "yiq"]),
            ("dqanim delta", [dqanim, "diff", a, b, "--threshold", "2", "--ignore-aa"]),
            ("dqanim ssim", [dqanim, "diff", a, b, "--metric", "ssim"]),
            # The start of the binary alone (dynamic loading, most of it libassimp's relocations):
            # the part of every dqanim command that is not the comparison.
            ("dqanim start", [dqanim, "--version"]),
        ]
        pixelmatch = os.path.join(modules, "pixelmatch", "bin", "pixelmatch")
        # The node tools/install-npm-peers.sh found working and linked beside node_modules.
        node = os.path.join(os.path.dirname(modules), "node")
        if os.access(node, os.X_OK) and os.path.exists(pixelmatch):
            tools.append(("pixelmatch", [node, pixelmatch, a, b, "", "0.1", "false"]))
        else:
            print(f"pixelmatch: not installed in {modules} (tools/install-npm-peers.sh); skipped")
        odiff = os.path.join(modules, "@odiff", "linux-x64", "odiff")
        launcher = os.path.join(modules, ".bin", "odiff")
        if os.path.exists(odiff):
            tools.append(("odiff", [odiff, a, b, "--threshold", "0.1", "--antialiasing"]))
        else:
            print(f"odiff: not installed in {modules} (tools/install-npm-peers.sh); skipped")
        if os.path.exists(launcher):
            tools.append(("odiff-bin", [launcher, a, b, "--threshold", "0.1", "--antialiasing"]))

        for round_index in range(args.rounds):
            if args.rounds > 1:
                print(f"--- round {round_index + 1} of {args.rounds}")
            measure(tools, args.runs, a, b)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
