#!/usr/bin/python3
"""How a render scales over processes: the figures of docs/scaling.md, measured on this machine.

    /usr/bin/python3 tests/benchmarks/scaling.py [--build build/default] [--size 1920x1080]
                     [--samples 4] [--frames 13] [--shard-frames 6] [--tasks 4] [--json FILE]

Every figure comes from whole `dqanim render` processes of scenes/helix_cube.json (exec to exit,
as a scheduler's task runs them), each into a folder of its own:
  - per-frame time t_f and start-up s0 of one process (`-j 1`): renders of 1 and of --frames
    frames; t_f is the slope, s0 = wall(1 frame) − t_f (exec, scene, GL context, first frame's
    programs and shader JIT); the same with two such processes at once (two workers on the
    machine's cores);
  - bytes per frame with --png fast (the default) and --png small;
  - the model's prediction for a job of 2·k shards of --shard-frames frames on two processes
    (wall = ⌈tasks / 2⌉ · (s0 + S · t_f)), then the job itself: the shards run by a pool of two
    (what a two-task Slurm node does), and, when Dask's distributed is installed, the same frames
    through dqanim.distributed on a LocalCluster of two workers (start-up once per worker), with
    Dask's default worker environment and with none;
  - the load average before and after, since the machine may be shared.
Prints a table and, with --json, writes the figures.
"""
import argparse
import concurrent.futures
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
HELIX = os.path.join(ROOT, "scenes", "helix_cube.json")


def scene_of(frames, work):
    """scenes/helix_cube.json with `frames` frames over the same motion, in `work`."""
    text = open(HELIX, encoding="utf-8").read().replace('"frames": 120', f'"frames": {frames}')
    text = text.replace('"$schema": "../docs/scene.schema.json",', "")
    path = os.path.join(work, "helix.json")
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


class Bench:
    def __init__(self, args, work):
        self.args, self.work = args, work
        self.dqanim = os.path.join(args.build, "tools", "dqanim")
        self.scene = scene_of(args.tasks * args.shard_frames, work)
        self.runs = 0

    def render(self, frames, *extra):
        """Wall seconds of one `dqanim render` process of `frames` ("A:B"), and its folder."""
        self.runs += 1
        out = os.path.join(self.work, f"run{self.runs}")
        argv = [self.dqanim, "render", self.scene, "-o", out, "--size", self.args.size, "--samples",
                str(self.args.samples), "--frames", frames, "-j", "1", "--quiet", *extra]
        t0 = time.perf_counter()
        r = subprocess.run(argv, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        if r.returncode != 0:
            sys.exit(f"{' '.join(argv)} exited {r.returncode}: {r.stderr}")
        return wall, out

    def at_once(self, processes, frames, *extra):
        """`processes` renders of `frames` started together: their walls."""
        with concurrent.futures.ThreadPoolExecutor(processes) as pool:
            runs = [pool.submit(self.render, frames, *extra) for _ in range(processes)]
            return [r.result()[0] for r in runs]

    def per_frame(self, processes):
        """(t_f, s0) of each of `processes` processes running at once: medians of 3 rounds."""
        n = self.args.frames
        one = sorted(w for _ in range(3) for w in self.at_once(processes, "0:0"))
        many = sorted(w for _ in range(3) for w in self.at_once(processes, f"0:{n - 1}"))
        wall1, walln = one[len(one) // 2], many[len(many) // 2]
        t_f = (walln - wall1) / (n - 1)
        return t_f, wall1 - t_f

    def bytes_per_frame(self, png):
        _, out = self.render("0:3", "--png", png)
        sizes = [os.path.getsize(os.path.join(out, f)) for f in os.listdir(out)
                 if f.startswith("frame_")]
        return sum(sizes) / len(sizes)

    def sharded_job(self, tasks):
        """Wall of the scene's render as `tasks` shards (`--shard k/tasks`) run two at a time."""
        out = os.path.join(self.work, "sharded")
        t0 = time.perf_counter()
        with concurrent.futures.ThreadPoolExecutor(2) as pool:
            runs = [pool.submit(subprocess.run, [
                self.dqanim, "render", self.scene, "-o", out, "--size", self.args.size,
                "--samples", str(self.args.samples), "--shard", f"{k}/{tasks}",
                "-j", "1", "--quiet"], capture_output=True) for k in range(tasks)]
            codes = [r.result().returncode for r in runs]
        wall = time.perf_counter() - t0
        if any(codes):
            sys.exit(f"a shard failed: exit codes {codes}")
        return wall

    def dask_job(self, shard_frames, environ):
        """(wall, frames per worker) of dqanim.distributed.render of the scene on a LocalCluster
        of two workers, or None without Dask. The cluster's start is not counted (a cluster is up
        before a job comes); each worker's first task opens the scene and GL (s0 once).
        environ: the workers' environment from their nanny: Dask's default (None), or {} for
        none (Dask sets MALLOC_TRIM_THRESHOLD_=65536 and OMP_NUM_THREADS=1 by default)."""
        sys.path.insert(0, os.path.join(self.args.build, "python"))
        try:
            import dask
            import distributed
            import dqanim.distributed
        except ImportError:
            return None
        os.environ.setdefault("DQANIM_EXECUTABLE", self.dqanim)
        size = tuple(map(int, self.args.size.split("x")))
        config = {} if environ is None else {"distributed.nanny.pre-spawn-environ": environ}
        with dask.config.set(config), distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      host="127.0.0.1", dashboard_address=None) as cluster, \
                distributed.Client(cluster) as client:
            out = os.path.join(self.work, "dask-bare" if environ == {} else "dask")
            summary = dqanim.distributed.render(self.scene, out,
                                                client, frames_per_task=shard_frames,
                                                size=size, samples=self.args.samples,
                                                progress=False, verify=False)
        return summary["seconds"], summary["workers"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "default"))
    parser.add_argument("--size", default="1920x1080")
    parser.add_argument("--samples", type=int, default=4)
    parser.add_argument("--frames", type=int, default=13)
    parser.add_argument("--shard-frames", type=int, default=6, help="frames per shard S")
    parser.add_argument("--tasks", type=int, default=4,
                        help="shards of the job the model predicts (the scene has tasks·S frames)")
    parser.add_argument("--json")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="dqanim-scaling-")
    try:
        figures = measure(Bench(args, work), args)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(figures, f, indent=2)


def measure(bench, args):
    load_before = os.getloadavg()
    t1, s1 = bench.per_frame(1)
    t2, s2 = bench.per_frame(2)
    fast, small = bench.bytes_per_frame("fast"), bench.bytes_per_frame("small")
    S, tasks = args.shard_frames, args.tasks
    predicted = math.ceil(tasks / 2) * (s2 + S * t2)
    measured = bench.sharded_job(tasks)
    # Dask: s0 once per worker, then every task's frames at t_f (the workers' share of them).
    dask_predicted = s2 + math.ceil(tasks / 2) * S * t2
    dask = bench.dask_job(S, None)
    dask_bare = bench.dask_job(S, {})
    load_after = os.getloadavg()
    figures = {
        "size": args.size, "samples": args.samples, "cores": os.cpu_count(),
        "load_before": load_before, "load_after": load_after,
        "one_process": {"t_f": t1, "s0": s1, "frames_per_s": 1 / t1},
        "two_processes": {"t_f": t2, "s0": s2, "frames_per_s": 2 / t2},
        "bytes_per_frame": {"fast": fast, "small": small},
        "shard_frames_for_5_percent": math.ceil(19 * s2 / t2),
        "sharded_job": {"tasks": tasks, "shard_frames": S, "predicted_s": predicted,
                        "measured_s": measured},
        "dask_job": None if dask is None else {
            "tasks": tasks, "frames_per_task": S, "predicted_s": dask_predicted,
            "measured_s": dask[0], "frames_per_worker": dask[1],
            "measured_s_without_dask_environ": dask_bare[0]},
    }
    print(f"{args.size}, {args.samples} samples, {os.cpu_count()} cores, load "
          f"{load_before[0]:.1f} → {load_after[0]:.1f}")
    print(f"one process:   t_f {t1:.3f} s/frame ({1 / t1:.2f} frames/s), start-up s0 {s1:.2f} s")
    print(f"two processes: t_f {t2:.3f} s/frame each ({2 / t2:.2f} frames/s together), "
          f"s0 {s2:.2f} s")
    print(f"bytes per frame: {fast / 1e6:.2f} MB (--png fast), {small / 1e6:.2f} MB (small)")
    print(f"start-up under 5 % of a task: shards of ≥ {figures['shard_frames_for_5_percent']} "
          f"frames (19·s0/t_f)")
    print(f"{tasks} shards of {S} frames on two processes: model {predicted:.1f} s, measured "
          f"{measured:.1f} s ({100 * (measured - predicted) / predicted:+.0f} %)")
    if dask is not None:
        print(f"the same on Dask, 2 workers: model {dask_predicted:.1f} s, measured {dask[0]:.1f} s "
              f"({100 * (dask[0] - dask_predicted) / dask_predicted:+.0f} %), frames per worker "
              f"{sorted(dask[1].values())}")
        print(f"  with the workers' environment empty (no MALLOC_TRIM_THRESHOLD_, OMP_NUM_THREADS): "
              f"{dask_bare[0]:.1f} s ({100 * (dask_bare[0] - dask_predicted) / dask_predicted:+.0f} %)")
    return figures


if __name__ == "__main__":
    main()
