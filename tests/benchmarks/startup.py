#!/usr/bin/python3
"""Start-up of `dqanim render`, side by side with matplotlib, in one run.

    /usr/bin/python3 tests/benchmarks/startup.py [--build build/default] [--rounds 7] [--busy-core]

Times whole processes, exec to exit (the PNGs are written before the process exits):

    one frame     dqanim render scenes/helix_cube.json --frames 0:0   (640×480, the default scene
                  with its overlays: ground, axes, trail)
    120 frames    dqanim render tests/benchmarks/scenes/helix_cube_plain.json  (the reference
                  job: the helix cube, 640×480, 4 samples, no overlays)
    120 frames -j1  the same on one renderer
    120 frames -j2  the same on two renderers (the default picks by the free cores:
                  renderer/render_pool.hpp, defaultRenderers())
    matplotlib    tests/benchmarks/peers/helix_cube_matplotlib.py: the same 120 frames with
                  mplot3d (Agg), Python's start-up included

Each round runs every job once, into a fresh folder, so that a load change on the machine
touches all of them alike; the medians, the ranges and the ratios are printed. `dqanim render
--stats` of the one-frame job is printed too: where its start-up went. matplotlib comes from
Debian's python3-matplotlib (/usr/bin/python3); it is skipped with a message when missing.
--busy-core keeps one core busy with a spinning process while the rounds run, as another job on a
loaded CI machine would (docs/performance.md, "How many renderers").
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


def has_matplotlib():
    return subprocess.run(["/usr/bin/python3", "-c", "import matplotlib"],
                          stderr=subprocess.DEVNULL).returncode == 0


def jobs(dqanim):
    default = os.path.join(ROOT, "scenes", "helix_cube.json")
    plain = os.path.join(ROOT, "tests", "benchmarks", "scenes", "helix_cube_plain.json")
    listed = {
        "one frame": lambda out: [dqanim, "render", default, "--frames", "0:0", "-o", out,
                                  "--quiet"],
        "120 frames": lambda out: [dqanim, "render", plain, "-o", out, "--quiet"],
        "120 frames -j1": lambda out: [dqanim, "render", plain, "-o", out, "--quiet", "-j", "1"],
        "120 frames -j2": lambda out: [dqanim, "render", plain, "-o", out, "--quiet", "-j", "2"],
    }
    if has_matplotlib():
        script = os.path.join(ROOT, "tests", "benchmarks", "peers", "helix_cube_matplotlib.py")
        listed["matplotlib"] = lambda out: ["/usr/bin/python3", script, out]
    else:
        print("matplotlib: not installed (apt-get install python3-matplotlib); skipped")
    return listed


def run_once(command, scratch):
    out = os.path.join(scratch, "out")
    shutil.rmtree(out, ignore_errors=True)
    start = time.perf_counter()
    subprocess.run(command(out), check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "default"))
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--busy-core", action="store_true",
                        help="keep one core busy with a spinning process during the rounds")
    args = parser.parse_args()
    dqanim = os.path.join(args.build, "tools", "dqanim")
    listed = jobs(dqanim)
    times = {name: [] for name in listed}
    with tempfile.TemporaryDirectory() as scratch:
        for name, command in listed.items():  # warm the page cache and Mesa's shader cache
            run_once(command, scratch)
        spinner = (subprocess.Popen(["/usr/bin/python3", "-c", "while True: pass"])
                   if args.busy_core else None)
        try:
            for _ in range(args.rounds):
                for name, command in listed.items():
                    times[name].append(run_once(command, scratch))
        finally:
            if spinner:
                spinner.kill()
                spinner.wait()
        stats = subprocess.run(
            [dqanim, "render", os.path.join(ROOT, "scenes", "helix_cube.json"), "--frames", "0:0",
             "-o", os.path.join(scratch, "stats"), "--stats", "--quiet"],
            check=True, capture_output=True, text=True).stdout
    with open("/proc/loadavg") as f:
        load = f.read().split()[0]
    busy = ", one core kept busy" if args.busy_core else ""
    print(f"{args.rounds} rounds, load average {load}{busy}; wall seconds, exec to exit")
    medians = {name: statistics.median(t) for name, t in times.items()}
    for name, t in times.items():
        print(f"  {name:16s} median {medians[name]:.3f}  range {min(t):.3f}-{max(t):.3f}")
    if "matplotlib" in medians:
        print(f"  matplotlib / dqanim 120 frames: {medians['matplotlib'] / medians['120 frames']:.1f}x")
    print(f"  120 frames default / -j1: {medians['120 frames'] / medians['120 frames -j1']:.2f}, "
          f"-j2 / -j1: {medians['120 frames -j2'] / medians['120 frames -j1']:.2f}")
    print("dqanim render --stats of the one-frame job:")
    sys.stdout.write("".join("  " + line + "\n" for line in stats.splitlines()
                             if line.startswith(("start-up", "  ", "renderers"))))


if __name__ == "__main__":
    main()
