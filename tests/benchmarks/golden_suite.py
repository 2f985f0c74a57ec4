#!/usr/bin/python3
"""The project's golden suite two ways, side by side in one run.

    /usr/bin/python3 tests/benchmarks/golden_suite.py [--build build/default] [--rounds 5]

    per frame      what the suite did before `dqanim golden`: one `dqanim render SCENE --size
                   160x120 --frames i:i --png small` process per golden frame, then one
                   `dqanim diff GOLDEN ACTUAL BOUNDS` process per scene
    golden check   `dqanim golden check tests/golden/manifest.txt`: one process, one render pool

Both read tests/golden/manifest.txt and compare against tests/golden/. Rounds alternate the two
so that a load change touches both alike; the medians, ranges and the ratio are printed.
"""
import argparse
import os
import shutil
import statistics
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MANIFEST = os.path.join(ROOT, "tests", "golden", "manifest.txt")


def entries():
    """(scene, frames, size, bounds, stem) of every manifest line."""
    rows = []
    with open(MANIFEST) as f:
        for line in f:
            words = line.split("#")[0].split()
            if not words:
                continue
            scene = os.path.normpath(os.path.join(os.path.dirname(MANIFEST), words[0]))
            options = words[2:]
            size = options[options.index("--size") + 1]
            bounds = [w for k, w in enumerate(options)
                      if w != "--size" and (k == 0 or options[k - 1] != "--size")]
            stem = os.path.splitext(os.path.basename(scene))[0]
            rows.append((scene, [int(x) for x in words[1].split(",")], size, bounds, stem))
    return rows


def per_frame(dqanim, scratch):
    for scene, frames, size, bounds, stem in entries():
        out = os.path.join(scratch, stem)
        shutil.rmtree(out, ignore_errors=True)
        for i in frames:
            subprocess.run([dqanim, "render", scene, "-o", out, "--size", size, "--frames",
                            f"{i}:{i}", "--png", "small", "--force", "--quiet"], check=True)
        subprocess.run([dqanim, "diff", os.path.join(ROOT, "tests", "golden", stem), out] + bounds,
                       check=True, stdout=subprocess.DEVNULL)


def golden_check(dqanim, scratch):
    subprocess.run([dqanim, "golden", "check", MANIFEST], check=True, stdout=subprocess.DEVNULL)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "default"))
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    dqanim = os.path.join(args.build, "tools", "dqanim")
    ways = {"per frame": per_frame, "golden check": golden_check}
    times = {name: [] for name in ways}
    frames = sum(len(e[1]) for e in entries())
    with tempfile.TemporaryDirectory() as scratch:
        for way in ways.values():
            way(dqanim, scratch)  # warm caches
        for _ in range(args.rounds):
            for name, way in ways.items():
                start = time.perf_counter()
                way(dqanim, scratch)
                times[name].append(time.perf_counter() - start)
    with open("/proc/loadavg") as f:
        load = f.read().split()[0]
    print(f"golden suite: {len(entries())} scenes, {frames} frames; {args.rounds} rounds, "
          f"load average {load}")
    medians = {name: statistics.median(t) for name, t in times.items()}
    for name, t in times.items():
        print(f"  {name:13s} median {medians[name]:.3f} s  range {min(t):.3f}-{max(t):.3f}")
    print(f"  per frame / golden check: {medians['per frame'] / medians['golden check']:.1f}x")


if __name__ == "__main__":
    main()
