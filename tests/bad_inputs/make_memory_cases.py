#!/usr/bin/env python3
"""Makes the large inputs of the memory cases at test time: make_memory_cases.py KIND DIR [N]
writes DIR/scene.json and the files it names (tests/bad_inputs/README.md, "setup" lines).

Each kind is an input that once made dqanim allocate without a bound (docs/robustness.md,
"glTF, trajectory, drive and export"); the comment of each says what it did. Files that only
need a size are sparse (truncate): a 2.5 GB buffer costs no disk. tests/benchmarks/memory_cases.py
measures the peak resident memory of each; the corpus (tests/bad_inputs/motion/) and
tests/cli/memory_budget_test.cpp check the refusals and the bounds. N scales a kind where it
says so (rows, frames, keys, bodies).
"""
import array
import base64
import json
import os
import struct
import sys

GIB = 1 << 30


def gltf_document(buffers, views, accessors, **rest):
    document = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                "buffers": buffers, "bufferViews": views, "accessors": accessors}
    document.update(rest)
    return document


def translation_animation(keys, uri, byte_length=None):
    """One node "link" with a LINEAR translation channel of `keys` keys read from `uri`."""
    times = 4 * keys
    return gltf_document(
        [{"byteLength": byte_length or 16 * keys, "uri": uri}],
        [{"buffer": 0, "byteOffset": 0, "byteLength": times},
         {"buffer": 0, "byteOffset": times, "byteLength": 12 * keys}],
        [{"bufferView": 0, "componentType": 5126, "count": keys, "type": "SCALAR"},
         {"bufferView": 1, "componentType": 5126, "count": keys, "type": "VEC3"}],
        nodes=[{"name": "link", "mesh": 0}],
        meshes=[{"primitives": [{"attributes": {"POSITION": 2}}]}],
        animations=[{"samplers": [{"input": 0, "output": 1}],
                     "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}]}])


def key_data(keys):
    """Times 0, 1e-3, … and translations (k·1e-3, 0, 0): float32, strictly increasing."""
    times = array.array("f", (k * 1e-3 for k in range(keys)))
    values = array.array("f", [0.0]) * (3 * keys)
    values[0::3] = times
    return times.tobytes() + values.tobytes()


def with_triangle(document, data):
    """Adds accessor 2: one triangle's POSITION after `data`, for the node's mesh."""
    triangle = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    document["buffers"][0]["byteLength"] = len(data) + len(triangle)
    document["bufferViews"].append({"buffer": 0, "byteOffset": len(data), "byteLength": 36})
    document["accessors"].append({"bufferView": 2, "componentType": 5126, "count": 3,
                                  "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]})
    return data + triangle


def glb(json_text, binary):
    """GLB 2.0: header, JSON chunk (padded with spaces), BIN chunk (padded with zeros)."""
    text = json_text.encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    length = 12 + 8 + len(text) + 8 + len(binary)
    return (b"glTF" + struct.pack("<II", 2, length) + struct.pack("<I", len(text)) + b"JSON" +
            text + struct.pack("<I", len(binary)) + b"BIN\0" + binary)


def write(path, data):
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def sparse(path, size):
    with open(path, "wb") as f:
        f.truncate(size)


def body(i, motion=None, mesh=None):
    b = {"name": "b%d" % i, "mesh": mesh or {"primitive": "cube"}}
    if motion:
        b["motion"] = motion
    return b


def scene(bodies, frames=2, width=64, height=48):
    return {"output": {"width": width, "height": height, "frames": frames}, "bodies": bodies}


def motion_or_mesh(kind, file):
    """A scene whose body moves by `file`'s node "link" or (node_mesh_*) draws its mesh."""
    if kind.startswith("node_mesh_"):
        return scene([body(0, mesh={"file": file, "node": "link"})])
    return scene([body(0, motion={"type": "gltf", "file": file, "node": "link"})])


def make_case(kind, out, n):
    os.makedirs(out, exist_ok=True)
    doc = None
    if kind in ("gltf_buffer_2_5_gb", "node_mesh_buffer_2_5_gb"):
        # Read whole with no bound: a 2.5 GB buffer file was 2.5 GB resident.
        doc = translation_animation(2, "big.bin", byte_length=5 * GIB // 2)
        with_triangle(doc, key_data(2))
        doc["buffers"][0]["byteLength"] = 5 * GIB // 2
        sparse(os.path.join(out, "big.bin"), 5 * GIB // 2)
        write(os.path.join(out, "motion.gltf"), json.dumps(doc))
        write(os.path.join(out, "scene.json"), json.dumps(motion_or_mesh(kind, "motion.gltf")))
    elif kind in ("gltf_buffer_directory", "node_mesh_buffer_directory"):
        # A node mesh's buffer that is a directory ended as "out of memory: std::bad_alloc",
        # exit 1; a motion's as "out of memory while reading the scene", naming neither file.
        doc = translation_animation(2, "data.bin")
        with_triangle(doc, key_data(2))
        os.makedirs(os.path.join(out, "data.bin"), exist_ok=True)
        write(os.path.join(out, "motion.gltf"), json.dumps(doc))
        write(os.path.join(out, "scene.json"), json.dumps(motion_or_mesh(kind, "motion.gltf")))
    elif kind == "node_mesh_glb_400_mb":
        # Node meshes were read in this process with no element limit: a 400 MB GLB of one
        # mesh (33 million vertices) took 3.1 GB. The BIN chunk is sparse zeros.
        vertices = n or 33_333_333
        doc = gltf_document(
            [{"byteLength": 12 * vertices}],
            [{"buffer": 0, "byteOffset": 0, "byteLength": 12 * vertices}],
            [{"bufferView": 0, "componentType": 5126, "count": vertices, "type": "VEC3",
              "min": [0, 0, 0], "max": [0, 0, 0]}],
            nodes=[{"name": "link", "mesh": 0}],
            meshes=[{"primitives": [{"attributes": {"POSITION": 0}}]}])
        text = json.dumps(doc).encode()
        text += b" " * (-len(text) % 4)
        binary = 12 * vertices
        length = 12 + 8 + len(text) + 8 + binary
        path = os.path.join(out, "mesh.glb")
        with open(path, "wb") as f:
            f.write(b"glTF" + struct.pack("<II", 2, length) + struct.pack("<I", len(text)) +
                    b"JSON" + text + struct.pack("<I", binary) + b"BIN\0")
            f.truncate(length)
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(0, mesh={"file": "mesh.glb", "node": "link"})])))
    elif kind in ("data_uri_300_mb", "node_mesh_data_uri_300_mb"):
        # A 300 MB data: URI was 2.1 GB resident (the text, tinygltf's JSON document, the
        # decoded bytes). N: the URI's size in MB.
        size = (n or 300) * 1000 * 1000
        keys = 2
        data = key_data(keys)
        doc = translation_animation(keys, "@URI@")
        data = with_triangle(doc, data)
        payload = (size * 3 // 4) // 3 * 3
        doc["buffers"][0]["byteLength"] = payload
        prefix = "data:application/octet-stream;base64,"
        encoded = base64.b64encode(data + b"\0" * (payload - len(data))).decode()
        text = json.dumps(doc).replace("@URI@", prefix + encoded)
        write(os.path.join(out, "motion.gltf"), text)
        write(os.path.join(out, "scene.json"), json.dumps(motion_or_mesh(kind, "motion.gltf")))
    elif kind == "resample_spline_keys":
        # "resample": "spline" had no key cap: 2·10^6 keys took 3.6 GB. N: the keys.
        keys = n or 2_000_000
        write(os.path.join(out, "keys.bin"), key_data(keys))
        write(os.path.join(out, "motion.gltf"), json.dumps(translation_animation(keys, "keys.bin")))
        motion = {"type": "gltf", "file": "motion.gltf", "node": "link", "resample": "spline"}
        write(os.path.join(out, "scene.json"), json.dumps(scene([body(0, motion=motion)])))
    elif kind == "tum_shared_by_10_bodies":
        # Each body read its own copy of the file: 10 bodies × one 10^6-row TUM took 3.8 GB.
        # N: the rows.
        rows = n or 1_000_000
        with open(os.path.join(out, "run.tum"), "w") as f:
            for k in range(rows):
                f.write("%.3f %.4f 0 0 0 0 0 1\n" % (k * 0.01, k * 1e-4))
        motion = {"type": "trajectory", "file": "run.tum"}
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(i, motion=motion) for i in range(10)])))
    elif kind == "gltf_shared_by_10_bodies":
        # Each body read the whole glTF file again. N: the keys of its animation.
        keys = n or 1_000_000
        write(os.path.join(out, "keys.bin"), key_data(keys))
        write(os.path.join(out, "motion.gltf"), json.dumps(translation_animation(keys, "keys.bin")))
        motion = {"type": "gltf", "file": "motion.gltf", "node": "link"}
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(i, motion=motion) for i in range(10)])))
    elif kind == "golden_long_entry":
        # golden check / update held every frame of an entry (2000 × 1024×768 took 3.3 GB).
        # N: the frames. DIR/golden.json lists them; DIR/golden/ is the golden folder.
        frames = n or 2000
        motion = {"type": "helix", "alpha": 1, "beta": 0.1, "T": 4}
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(0, motion=motion)], frames=frames, width=1024, height=768)))
        write(os.path.join(out, "golden.json"),
              json.dumps({"golden": "golden",
                          "entries": [{"scene": "scene.json", "frames": "0:%d" % (frames - 1),
                                       "name": "long"}]}))
    elif kind == "export_frames_x_bodies":
        # export had no bound on frames × bodies. N: the bodies (10,000 frames each).
        bodies = n or 10000
        motion = {"type": "helix", "alpha": 1, "beta": 0.1, "T": 4}
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(i, motion=motion) for i in range(bodies)], frames=10000)))
    elif kind == "strobe_10000_bodies":
        # strobe -n 100 of 10,000 bodies took 2.3 GB. N: the bodies.
        bodies = n or 10000
        motion = {"type": "helix", "alpha": 1, "beta": 0.1, "T": 4}
        write(os.path.join(out, "scene.json"),
              json.dumps(scene([body(i, motion=motion) for i in range(bodies)])))
    else:
        sys.exit("make_memory_cases.py: unknown kind %r" % kind)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    make_case(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else 0)
