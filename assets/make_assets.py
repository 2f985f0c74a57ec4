#!/usr/bin/env python3
"""Writes the small test and demo meshes in this folder (run from anywhere: `python3 make_assets.py`).

Every mesh is written by hand-computed coordinates; nothing is downloaded. The output is
deterministic (same bytes on every run).
"""
import base64
import json
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(HERE, name), mode) as f:
        f.write(data)


# Regular tetrahedron with vertices on alternate corners of the cube [-1, 1]^3, no normals
# (the loader generates flat ones: every edge is sharper than 45 degrees), one material.
tet_v = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
tet_f = [(1, 2, 3), (1, 4, 2), (1, 3, 4), (2, 4, 3)]  # 1-based, counter-clockwise from outside
write("tetrahedron.mtl", "# dqanim asset: the tetrahedron's material\nnewmtl teal\nKd 0.10 0.60 0.55\n")
write("tetrahedron.obj",
      "# dqanim asset: regular tetrahedron on alternate corners of [-1, 1]^3\n"
      "mtllib tetrahedron.mtl\nusemtl teal\n"
      + "".join("v %d %d %d\n" % v for v in tet_v)
      + "".join("f %d %d %d\n" % f for f in tet_f))

# Wedge (triangular prism): triangle (0,0) (2,0) (0,1) in x-y, extruded along z over [0, 1]. ASCII STL.
def tri_normal(a, b, c):
    u = [b[i] - a[i] for i in range(3)]
    v = [c[i] - a[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(x * x for x in n))
    return [x / length for x in n]

A0, B0, C0 = (0, 0, 0), (2, 0, 0), (0, 1, 0)
A1, B1, C1 = (0, 0, 1), (2, 0, 1), (0, 1, 1)
wedge = [(A0, C0, B0), (A1, B1, C1),                      # bottom (-z), top (+z)
         (A0, B0, B1), (A0, B1, A1),                      # y = 0 side
         (A0, A1, C1), (A0, C1, C0),                      # x = 0 side
         (B0, C0, C1), (B0, C1, B1)]                      # slanted side
stl = ["solid wedge"]
for a, b, c in wedge:
    n = tri_normal(a, b, c)
    stl.append("  facet normal %.6f %.6f %.6f" % tuple(n))
    stl.append("    outer loop")
    for p in (a, b, c):
        stl.append("      vertex %.6f %.6f %.6f" % p)
    stl.append("    endloop")
    stl.append("  endfacet")
stl.append("endsolid wedge")
write("wedge.stl", "\n".join(stl) + "\n")

# Octahedron with unit vertices on the axes, per-vertex colours (axis colours), ASCII PLY.
oct_v = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
oct_c = [(230, 40, 30), (120, 20, 15), (30, 170, 40), (15, 85, 20), (30, 70, 230), (15, 35, 115)]
oct_f = [(0, 2, 4), (2, 1, 4), (1, 3, 4), (3, 0, 4), (2, 0, 5), (1, 2, 5), (3, 1, 5), (0, 3, 5)]
ply = ["ply", "format ascii 1.0", "comment dqanim asset: octahedron, unit vertices on the axes",
       "element vertex 6", "property float x", "property float y", "property float z",
       "property uchar red", "property uchar green", "property uchar blue",
       "element face 8", "property list uchar int vertex_indices", "end_header"]
ply += ["%d %d %d %d %d %d" % (v + c) for v, c in zip(oct_v, oct_c)]
ply += ["3 %d %d %d" % f for f in oct_f]
write("octahedron.ply", "\n".join(ply) + "\n")

# Square pyramid: base [-1, 1]^2 at z = 0, apex (0, 0, 1.5); its node is translated by (0, 0, 1)
# so the flattened mesh spans z in [1, 2.5]. glTF 2 with an embedded buffer, and the same as GLB.
pyr_p = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0, 0, 1.5)]
pyr_i = [0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4]
positions = b"".join(struct.pack("<3f", *p) for p in pyr_p)
indices = b"".join(struct.pack("<H", i) for i in pyr_i)
indices += b"\0" * (-len(indices) % 4)
blob = positions + indices


def gltf_document(uri):
    buffer = {"byteLength": len(blob)}
    if uri is not None:
        buffer["uri"] = uri
    return {
        "asset": {"version": "2.0", "generator": "dqanim assets/make_assets.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "pyramid", "mesh": 0, "translation": [0, 0, 1]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.3, 0.6, 1.0]}}],
        "buffers": [buffer],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": len(positions), "target": 34962},
            {"buffer": 0, "byteOffset": len(positions), "byteLength": len(pyr_i) * 2,
             "target": 34963},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": len(pyr_p), "type": "VEC3",
             "min": [-1, -1, 0], "max": [1, 1, 1.5]},
            {"bufferView": 1, "componentType": 5123, "count": len(pyr_i), "type": "SCALAR"},
        ],
    }


uri = "data:application/octet-stream;base64," + base64.b64encode(blob).decode("ascii")
write("pyramid.gltf", json.dumps(gltf_document(uri), indent=1, sort_keys=True) + "\n")
chunk_json = json.dumps(gltf_document(None), sort_keys=True).encode("ascii")
chunk_json += b" " * (-len(chunk_json) % 4)
glb = struct.pack("<I4s", len(chunk_json), b"JSON") + chunk_json
glb += struct.pack("<I4s", len(blob), b"BIN\0") + blob
write("pyramid.glb", struct.pack("<4sII", b"glTF", 2, 12 + len(glb)) + glb)


# A drone's figure-eight flight as a TUM trajectory (timestamp tx ty tz qx qy qz qw), 10 Hz for
# one 8 s loop from a Unix time, written like the TUM RGB-D ground truth: 4 decimals for the time,
# 6 for the pose, and every quaternion with qw >= 0 (so its sign flips between rows where the
# heading passes ±180°; the reader's shortest path undoes that). Path: x = 4 sin θ,
# y = 2.2 sin 2θ, z = 1.8 + 0.4 cos θ, θ = 2π t / 8. Attitude: heading along the velocity (yaw ψ),
# banked into the turn as in a coordinated turn (roll φ = −atan(|v| ψ̇ / g)), nose down by
# 4° per m/s of speed; R = Rz(ψ) Ry(pitch) Rx(φ), body x forward, y left, z up.
def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz,
            aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw)


def axis_quat(axis, angle):
    s = math.sin(angle / 2)
    return (math.cos(angle / 2),) + tuple(s * c for c in axis)


def figure_eight_rows(period=8.0, rate=10, g=9.81):
    omega = 2 * math.pi / period
    rows = []
    for i in range(int(period * rate) + 1):
        t = i / rate
        th = omega * t
        p = (4 * math.sin(th), 2.2 * math.sin(2 * th), 1.8 + 0.4 * math.cos(th))
        v = (4 * omega * math.cos(th), 4.4 * omega * math.cos(2 * th), -0.4 * omega * math.sin(th))
        a = (-4 * omega ** 2 * math.sin(th), -8.8 * omega ** 2 * math.sin(2 * th))
        speed_xy2 = v[0] ** 2 + v[1] ** 2
        yaw = math.atan2(v[1], v[0])
        yaw_rate = (v[0] * a[1] - v[1] * a[0]) / speed_xy2
        roll = -math.atan(math.sqrt(speed_xy2) * yaw_rate / g)
        pitch = math.radians(4) * math.sqrt(speed_xy2)
        q = quat_mul(axis_quat((0, 0, 1), yaw),
                     quat_mul(axis_quat((0, 1, 0), pitch), axis_quat((1, 0, 0), roll)))
        if q[0] < 0:
            q = tuple(-c for c in q)
        rows.append("%.4f %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n"
                    % ((1700000000 + t,) + p + (q[1], q[2], q[3], q[0])))
    return rows


os.makedirs(os.path.join(HERE, "trajectories"), exist_ok=True)
write(os.path.join("trajectories", "figure_eight.tum"),
      "# dqanim asset: a drone's banked figure-eight, 8 s at 10 Hz (assets/make_assets.py)\n"
      "# timestamp tx ty tz qx qy qz qw\n" + "".join(figure_eight_rows()))
