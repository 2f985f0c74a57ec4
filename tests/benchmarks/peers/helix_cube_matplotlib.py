#!/usr/bin/python3
"""The start-up benchmark's reference job in matplotlib: the cube [-1, 1]^3 on the helix of
Example 2.7 (alpha 2, beta 0.5, T = 2 pi, turning about its z axis by 2 pi t / T), 120 frames of
640×480 PNG over t in [0, 4 pi], shaded faces, as tests/benchmarks/scenes/helix_cube_plain.json
draws it. What a user would write with matplotlib's mplot3d (Agg backend, no display).

    /usr/bin/python3 helix_cube_matplotlib.py OUT_DIR
"""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

ALPHA, BETA, T = 2.0, 0.5, 2 * math.pi
FRAMES, END = 120, 4 * math.pi
FACES = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
CORNERS = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]


def pose(t):
    """The cube's corners at time t: rotated about z by 2 pi t / T, moved along the helix."""
    a = 2 * math.pi * t / T
    c, s = math.cos(a), math.sin(a)
    centre = (ALPHA * math.cos(t) - ALPHA, ALPHA * math.sin(t), BETA * t)
    return [(c * x - s * y + centre[0], s * x + c * y + centre[1], z + centre[2])
            for x, y, z in CORNERS]


def shaded(face):
    """The cube's colour lit by one directional light (Lambert, ambient 0.35)."""
    (ax_, ay, az), (bx, by, bz), (cx, cy, cz) = face[0], face[1], face[2]
    u, v = (bx - ax_, by - ay, bz - az), (cx - ax_, cy - ay, cz - az)
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(c * c for c in n)) or 1.0
    light = (0.15, -0.55, 0.8)
    lambert = abs(sum(a * b for a, b in zip(n, light))) / length
    k = min(1.0, 0.35 + 0.8 * lambert)
    return (0.87 * k, 0.45 * k, 0.2 * k)


def main(out):
    os.makedirs(out, exist_ok=True)
    fig = plt.figure(figsize=(6.4, 4.8), dpi=100)
    ax = fig.add_subplot(projection="3d")
    for i in range(FRAMES):
        t = END * i / (FRAMES - 1)
        ax.cla()
        ax.set_axis_off()
        ax.set_xlim(-5, 1), ax.set_ylim(-3, 3), ax.set_zlim(-1, 8)
        ax.set_box_aspect((6, 6, 9))  # equal units on the three axes, as dqanim draws them
        corners = pose(t)
        faces = [[corners[k] for k in face] for face in FACES]
        ax.add_collection3d(Poly3DCollection(faces, facecolors=[shaded(f) for f in faces],
                                             edgecolor="k", linewidths=0.5))
        fig.savefig(os.path.join(out, "frame_%04d.png" % i))
    plt.close(fig)


if __name__ == "__main__":
    main(sys.argv[1])
