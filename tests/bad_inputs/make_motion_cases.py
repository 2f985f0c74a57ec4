#!/usr/bin/env python3
"""Makes the inputs of tests/bad_inputs/motion/ at test time: make_motion_cases.py KIND DIR writes
DIR/scene.json and the glTF or trajectory file it names (README.md, "setup" lines).

Each case is a scene whose motion (or glTF node mesh, node_mesh_*) dqanim must refuse with a message instead of crashing, aborting
or hanging; the comment of each kind says what it did before. Large files (10^5 nested arrays,
a header of 4·10^5 columns) and FIFOs cannot be committed, so every kind is made here.
"""
import base64
import json
import os
import struct
import sys

DEPTH = 100000
COLUMNS = 400000


def embedded(data):
    return "data:application/octet-stream;base64," + base64.b64encode(data).decode()


def gltf(values=(0, 0, 0, 1, 0, 0), path="translation", target=0, node=None, uri=None):
    """One node "link" whose `path` is LINEAR over t = 0, 1 (VEC3, or VEC4 for rotations)."""
    times = struct.pack("<2f", 0, 1)
    data = struct.pack("<%df" % len(values), *values)
    node = dict({"name": "link"}, **(node or {}))
    return {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [node],
            "buffers": [{"byteLength": len(times) + len(data),
                         "uri": uri or embedded(times + data)}],
            "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": len(times)},
                            {"buffer": 0, "byteOffset": len(times), "byteLength": len(data)}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR"},
                          {"bufferView": 1, "componentType": 5126, "count": 2,
                           "type": "VEC4" if path == "rotation" else "VEC3"}],
            "animations": [{"samplers": [{"input": 0, "output": 1, "interpolation": "LINEAR"}],
                            "channels": [{"sampler": 0,
                                          "target": {"node": target, "path": path}}]}]}


def deep_extras(document):
    """The document's JSON with "extras" of DEPTH nested arrays."""
    text = json.dumps(document)
    return text[:-1] + ', "extras": ' + "[" * DEPTH + "]" * DEPTH + "}"


def glb(text):
    """A GLB holding only the JSON chunk `text` (padded with spaces to 4 bytes)."""
    data = text.encode()
    data += b" " * (-len(data) % 4)
    return (b"glTF" + struct.pack("<II", 2, 12 + 8 + len(data)) +
            struct.pack("<I", len(data)) + b"JSON" + data)


def motion_scene(motion):
    return {"bodies": [{"name": "b", "mesh": {"primitive": "cube"}, "motion": motion}]}


def write(path, data):
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def make_case(kind, out):
    os.makedirs(out, exist_ok=True)
    file = "motion.gltf"
    motion = {"type": "gltf", "file": file}
    if kind == "channel_node_99":
        # SIGSEGV: the channel's node was used as an index unchecked (a motion with no "node").
        write(os.path.join(out, file), json.dumps(gltf(target=99)))
    elif kind == "child_node_99":
        # The chain skipped a child that does not exist; now every node index is checked.
        write(os.path.join(out, file), json.dumps(gltf(node={"children": [99]})))
    elif kind == "sampler_output_accessor_99":
        document = gltf()
        document["animations"][0]["samplers"][0]["output"] = 99
        write(os.path.join(out, file), json.dumps(document))
    elif kind == "translation_1e300":
        # Aborted in export ("Quaternion::normalized(): the quaternion is zero", the camera
        # framed at 1e300) and printed poses of 1e300.
        write(os.path.join(out, file), json.dumps(gltf(node={"translation": [1e300, 0, 0]},
                                                       path="scale",
                                                       values=(1, 1, 1, 2, 2, 2))))
    elif kind == "deep_extras":
        # SIGSEGV: tinygltf's recursive conversion of "extras" overflowed the stack.
        write(os.path.join(out, file), deep_extras(gltf()))
    elif kind == "deep_extras_glb":
        file = "motion.glb"
        motion["file"] = file
        write(os.path.join(out, file), glb(deep_extras(gltf())))
    elif kind == "fifo_buffer":
        # Hung: tinygltf opened the buffer's FIFO with std::ifstream and waited for a writer.
        write(os.path.join(out, file), json.dumps(gltf(uri="fifo.bin")))
        os.mkfifo(os.path.join(out, "fifo.bin"))
    elif kind == "drive_speed_1e308":
        # Aborted in DualQuaternion::normalized(): θ = ω t overflowed, sin θ was NaN.
        motion = {"type": "motion_polynomial",
                  "coefficients": [[-1, 1, 0, 2, -2, 0, -1, -1], [-1, 1, -1, -2, 0, -1, 1, -2],
                                   [1, 0, 0, 0, 0, 0, 0, 0]],
                  "drive": {"joint": 1, "speed_deg_per_s": 1e308}}
    elif kind == "csv_header_400000_columns":
        # Minutes (a linear search of the names so far for every column) before it said anything;
        # the repeated column at the end is found in a fraction of a second now.
        file = "wide.csv"
        motion = {"type": "trajectory", "file": file}
        names = ["t", "x", "y", "z", "qw", "qx", "qy", "qz"]
        names += ["c%d" % i for i in range(COLUMNS - len(names))] + ["c7"]
        write(os.path.join(out, file), ",".join(names) + "\n")
    elif kind == "node_name_with_control_characters":
        # Printed raw: the newline forged a line of output, the ESC sequence cleared the terminal.
        write(os.path.join(out, file), json.dumps(gltf(node={"name": "a\n\x1b[2Jb"})))
        motion["node"] = "link"
    elif kind == "node_name_of_1000_bytes":
        # Printed whole: names are cut at 40 bytes.
        write(os.path.join(out, file), json.dumps(gltf(node={"name": "n" * 1000})))
        motion["node"] = "link"
    elif kind == "animation_name_with_control_characters":
        # Printed raw: an OSC sequence that retitles the terminal window.
        document = gltf()
        document["animations"][0]["name"] = "\x1b]0;owned\x07walk\r"
        write(os.path.join(out, file), json.dumps(document))
        motion["animation"] = "run"
    elif kind == "csv_column_with_control_characters":
        # Printed with '?' for each control byte, uncut beyond 40 bytes in lists; now escaped.
        file = "run.csv"
        motion = {"type": "trajectory", "file": file}
        write(os.path.join(out, file), "\x1b[2Jt,x,y,z,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n")
    elif kind == "node_mesh_deep_extras":
        # SIGSEGV, as deep_extras, when the node's mesh was read for `render`.
        write(os.path.join(out, file), deep_extras(gltf()))
        motion = None
    elif kind == "node_mesh_fifo_buffer":
        # Hung, as fifo_buffer, when the node's mesh was read for `render`.
        write(os.path.join(out, file), json.dumps(gltf(uri="fifo.bin")))
        os.mkfifo(os.path.join(out, "fifo.bin"))
        motion = None
    elif kind == "glb_bin_chunk_past_end":
        # A heap over-read: tinygltf's check of the BIN chunk leaves out its 8-byte header, so a
        # chunk claiming 8 bytes past the end of the file was read from beyond it.
        file = "motion.glb"
        motion["file"] = file
        document = gltf()
        data = base64.b64decode(document["buffers"][0].pop("uri").split(",", 1)[1])
        text = json.dumps(document).encode()
        text += b" " * (-len(text) % 4)
        length = 12 + 8 + len(text) + 8 + len(data)
        write(os.path.join(out, file),
              b"glTF" + struct.pack("<II", 2, length) + struct.pack("<I", len(text)) + b"JSON" +
              text + struct.pack("<I", len(data) + 8) + b"BIN\0" + data)
    elif kind == "export_key_times_1e8":
        # export wrote frame times 1e8 + k/24 as float key times, which collide (floats are 8 s
        # apart at 1e8): an invalid glTF file that dqanim's own reader refused.
        motion = {"type": "helix", "alpha": 1, "beta": 0.1, "T": 4}
        scene = motion_scene(motion)
        scene["time"] = {"start": 1e8, "end": 1e8 + 1}
        scene["output"] = {"width": 64, "height": 48, "frames": 25}
        write(os.path.join(out, "scene.json"), json.dumps(scene) + "\n")
        return
    else:
        sys.exit("make_motion_cases.py: unknown kind %r" % kind)
    scene = motion_scene(motion)
    if motion is None:  # the node's mesh instead
        scene = {"bodies": [{"name": "b", "mesh": {"file": file, "node": "link"}}]}
    write(os.path.join(out, "scene.json"), json.dumps(scene) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    make_case(sys.argv[1], sys.argv[2])
