#!/usr/bin/python3
"""The Python package's figures, side by side with its peers, in one process and one run.

    PYTHONPATH=build/default/python /usr/bin/python3 tests/benchmarks/python_benchmark.py \
        [--build build/default] [--pytransform3d DIR] [--rounds 5]

    sclerp 10^6       dqanim.sclerp of 10^6 pose pairs from numpy arrays ((N, 8), (N, 8), (N,)),
                      against pytransform3d's batch dual_quaternions_sclerp on the same arrays
                      (timed on 10^5 and scaled: it is pure numpy), when pytransform3d can be
                      imported (Debian has no package: --pytransform3d names a source checkout,
                      e.g. `git archive` of dfki-ric/pytransform3d 3.14.4)
    per call          one-pose dqanim.sclerp, DualQuaternion * DualQuaternion, against scipy's
                      Rotation * Rotation (Debian python3-scipy, when installed)
    Scene.render      a warm 640x480 frame of the default scene (scenes/helix_cube.json), against
                      a fresh `dqanim render --frames i:i` process of the same frame, and against
                      matplotlib's mplot3d re-drawing one warm figure of the reference cube
                      (tests/benchmarks/peers/helix_cube_matplotlib.py) into an array
    import dqanim     in a fresh interpreter, and what it loaded

Each figure is the median of --rounds rounds; the ratios compare figures of the same run.
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time
import timeit

import numpy as np

import dqanim

ROOT = pathlib.Path(__file__).resolve().parents[2]


def median_time(function, rounds):
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def per_call(statement, namespace, number=200_000, rounds=5):
    return min(timeit.repeat(statement, globals=namespace, number=number, repeat=rounds)) / number


def random_poses(rng, n):
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    t = rng.uniform(-3, 3, size=(n, 3))
    # Q = R + ε/2·T·R, written out for a batch
    w, x, y, z = q.T
    tx, ty, tz = t.T / 2
    dual = np.stack([-(tx * x + ty * y + tz * z), tx * w + ty * z - tz * y,
                     -tx * z + ty * w + tz * x, tx * y - ty * x + tz * w], axis=1)
    return np.concatenate([q, dual], axis=1)


def bench_sclerp(rounds, report):
    rng = np.random.default_rng(1)
    n = 1_000_000
    a, b, t = random_poses(rng, n), random_poses(rng, n), rng.uniform(0, 1, n)
    ours = median_time(lambda: dqanim.sclerp(a, b, t), rounds)
    report("sclerp 10^6 (dqanim)", ours, "s")
    try:
        from pytransform3d.trajectories import dual_quaternions_sclerp
    except ImportError as e:
        print(f"  pytransform3d: skipped ({e}; --pytransform3d DIR names a checkout)")
        return
    m = 100_000
    theirs = median_time(lambda: dual_quaternions_sclerp(a[:m], b[:m], t[:m]), rounds) * n / m
    report("sclerp 10^6 (pytransform3d, from 10^5)", theirs, "s")
    agree = np.max(np.abs(dqanim.sclerp(a[:m], b[:m], t[:m], shortest_path=True) -
                          dual_quaternions_sclerp(a[:m], b[:m], t[:m])))
    print(f"  pytransform3d / dqanim: {theirs / ours:.1f}x   (largest coefficient difference "
          f"{agree:.1e}; pytransform3d takes the shortest path)")


def bench_per_call(report):
    a, b = random_poses(np.random.default_rng(2), 2)
    p, q = dqanim.DualQuaternion(a), dqanim.DualQuaternion(b)
    namespace = {"dqanim": dqanim, "a": a, "b": b, "p": p, "q": q}
    report("one-pose sclerp(a, b, 0.5)", per_call("dqanim.sclerp(a, b, 0.5)", namespace), "us")
    report("DualQuaternion * DualQuaternion", per_call("p * q", namespace), "us")
    try:
        from scipy.spatial.transform import Rotation
    except ImportError:
        print("  scipy: skipped (Debian python3-scipy is not installed)")
        return
    namespace.update(r=Rotation.from_quat([0, 0, 0.6, 0.8]), s=Rotation.from_quat([0.6, 0, 0, 0.8]))
    report("scipy Rotation * Rotation", per_call("r * s", namespace, number=50_000), "us")


def bench_render(build, rounds, report):
    scene = dqanim.load_scene(ROOT / "scenes/helix_cube.json")
    scene.render(0)  # GL started, shaders compiled
    frames = range(1, 61)
    warm = statistics.median(
        median_time(lambda i=i: scene.render(i), 1) for i in frames for _ in range(max(1, rounds // 2)))
    report("Scene.render, warm 640x480", warm, "ms")
    executable = build / "tools/dqanim"
    with tempfile.TemporaryDirectory() as out:
        def fresh():
            subprocess.run([executable, "render", "scenes/helix_cube.json", "--frames", "30:30",
                            "-o", out, "-q", "--force"], cwd=ROOT, check=True)
        process = median_time(fresh, rounds + 2)
    report("fresh `dqanim render --frames i:i`", process, "ms")
    print(f"  warm / fresh process: {warm / process:.3f}")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    except ImportError:
        print("  matplotlib: skipped (Debian python3-matplotlib is not installed)")
        return
    sys.path.insert(0, str(ROOT / "tests/benchmarks/peers"))
    import helix_cube_matplotlib as peer

    fig = plt.figure(figsize=(6.4, 4.8), dpi=100)
    ax = fig.add_subplot(projection="3d")

    def draw(i):
        t = peer.END * i / (peer.FRAMES - 1)
        ax.cla()
        ax.set_axis_off()
        ax.set_xlim(-5, 1), ax.set_ylim(-3, 3), ax.set_zlim(-1, 8)
        ax.set_box_aspect((6, 6, 9))
        corners = peer.pose(t)
        faces = [[corners[k] for k in face] for face in peer.FACES]
        ax.add_collection3d(Poly3DCollection(faces, facecolors=[peer.shaded(f) for f in faces],
                                             edgecolor="k", linewidths=0.5))
        fig.canvas.draw()
        return np.asarray(fig.canvas.buffer_rgba())

    draw(0)
    mpl = statistics.median(median_time(lambda i=i: draw(i), 1) for i in frames)
    report("matplotlib mplot3d, warm figure", mpl, "ms")
    print(f"  matplotlib / Scene.render: {mpl / warm:.1f}x")


def bench_import(report):
    code = ("import time, sys; s = time.perf_counter(); import dqanim; "
            "print(time.perf_counter() - s); "
            "print(sorted(m for m in ('scipy', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=os.environ, check=True).stdout.split("\n")
    report("import dqanim", float(out[0]), "ms")
    print(f"  imported with it: {out[1]}")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=str(ROOT / "build/default"))
    parser.add_argument("--pytransform3d", help="a folder holding the pytransform3d package")
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    if args.pytransform3d:
        sys.path.insert(0, args.pytransform3d)
    scale = {"s": 1, "ms": 1e3, "us": 1e6}

    def report(name, seconds, unit):
        print(f"{name:44s} {seconds * scale[unit]:10.3f} {unit}")

    print(f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    bench_import(report)
    bench_per_call(report)
    bench_sclerp(args.rounds, report)
    bench_render(pathlib.Path(args.build), args.rounds, report)


if __name__ == "__main__":
    main()
