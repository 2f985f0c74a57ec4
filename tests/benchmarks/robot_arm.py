#!/usr/bin/python3
"""Throughput of a URDF robot through the CLI: the Franka Panda (7 joints, DAE visual meshes,
about 135 000 triangles) at 640×480, 120 frames, `dqanim render --no-write --stats`.

    /usr/bin/python3 tests/benchmarks/robot_arm.py [--build build/default] [--rounds 3] [-j N]

Jobs: tests/benchmarks/scenes/robot_arm_plain.json (one sample per pixel, no overlays, no
contact shadows: what pybullet's CPU renderer draws, whose published figure is 47 frames/s) and
scenes/robot-arm.json as written (4 samples, ground grid, contact shadows, label). Each round runs
both; the median frames/s of each is printed with the machine's load average before and after
(the figure is only comparable between runs on an idle machine).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
JOBS = [("plain (1 sample, no overlays)", "tests/benchmarks/scenes/robot_arm_plain.json"),
        ("scenes/robot-arm.json", "scenes/robot-arm.json")]


def frames_per_second(dqanim, scene, jobs):
    args = [dqanim, "render", scene, "--no-write", "--stats", "--quiet"]
    if jobs:
        args += ["-j", str(jobs)]
    r = subprocess.run(args, cwd=ROOT, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{' '.join(args)}: exit {r.returncode}: {r.stderr.strip()}")
    m = re.search(r"^wall: [0-9.]+ s, ([0-9.]+) frames/s", r.stdout, re.M)
    if not m:
        sys.exit(f"{' '.join(args)}: no frames/s in --stats:\n{r.stdout}")
    return float(m.group(1))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build/default")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("-j", "--jobs", type=int, default=0, help="renderers (default: dqanim's)")
    a = parser.parse_args()
    dqanim = os.path.join(ROOT, a.build, "tools", "dqanim")
    load_before = os.getloadavg()
    rates = {name: [] for name, _ in JOBS}
    for _ in range(a.rounds):
        for name, scene in JOBS:
            rates[name].append(frames_per_second(dqanim, scene, a.jobs))
    load_after = os.getloadavg()
    for name, values in rates.items():
        print(f"{name:32s} median {statistics.median(values):6.1f} frames/s "
              f"(range {min(values):.1f}–{max(values):.1f}, {len(values)} rounds)")
    print(f"load average (1, 5, 15 min): before {load_before[0]:.2f} {load_before[1]:.2f} "
          f"{load_before[2]:.2f}, after {load_after[0]:.2f} {load_after[1]:.2f} "
          f"{load_after[2]:.2f}; {os.cpu_count()} CPUs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
