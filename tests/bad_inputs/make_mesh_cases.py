#!/usr/bin/env python3
"""The mesh files of the bad-input corpus's mesh/ folder, and the cases made at test time.

    make_mesh_cases.py corpus            rewrites tests/bad_inputs/mesh/*.json and meshes/* byte
                                         for byte (not the .expected files)
    make_mesh_cases.py KIND DIR          makes case KIND in DIR: DIR/scene.json and what it names

The committed files are small; what cannot be committed (FIFOs, a symbolic link loop) or is
large (20,000 nested COLLADA nodes, 260 KB) is made at test time by a case's `setup` line
(tests/bad_inputs/README.md). Each function's docstring says what its file did to dqanim before
the checks of renderer/src/mesh_file_check.hpp and the isolated import existed.
"""
import json
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(HERE, "..", "..", "assets")

PLY_HEADER = ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
              "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
              "end_header\n")
PLY_BODY = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
TRIANGLE_OBJ = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"


def binary_header():
    return PLY_HEADER.replace("ascii", "binary_little_endian")


def binary_body():
    return struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<B3i", 3, 0, 1, 2)


def corpus_files():
    """name → bytes of every committed mesh file; the comment says what it did before."""
    files = {}
    # Hung: only a header (assimp waited for data that never came).
    files["ply_header_only.ply"] = PLY_HEADER
    files["ply_header_only_binary.ply"] = binary_header()
    # Hung: no end_header (assimp looped looking for it), ASCII, binary, or a comment line only.
    files["ply_without_end_header.ply"] = PLY_HEADER.replace("end_header\n", "")
    files["ply_without_end_header_binary.ply"] = binary_header().replace("end_header\n", "")
    files["ply_comment_only.ply"] = "ply\ncomment nothing else\n"
    # Quadratic time: 10^5 vertices declared, 3 there.
    files["ply_declares_100000_vertices_holds_3.ply"] = (
        "ply\nformat ascii 1.0\nelement vertex 100000\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
    # 1.25 GB allocated, never finished: 10^8 vertices declared in 188 bytes.
    files["ply_declares_1e8_vertices.ply"] = PLY_HEADER.replace("vertex 3", "vertex 100000000") + PLY_BODY
    # 2.4 GB: 2·10^8 faces declared.
    files["ply_declares_2e8_faces.ply"] = PLY_HEADER.replace("face 1", "face 200000000") + PLY_BODY
    # Aborted (ai_assert in TriangulateProcess): a face with no indices.
    files["ply_face_without_indices.ply"] = PLY_HEADER.replace("face 1", "face 2") + PLY_BODY + "0\n"
    # SIGSEGV: a binary PLY whose end_header is damaged.
    files["ply_binary_damaged_end_header.ply"] = (
        binary_header().replace("end_header", "end_headxr").encode() + binary_body())
    # 1.3 GB and 2.4 GB before failing: OFF counts of 10^8 vertices, 2·10^8 faces.
    files["off_declares_1e8_vertices.off"] = "OFF\n100000000 1 0\n0 0 0\n"
    files["off_declares_2e8_faces.off"] = "OFF\n3 200000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    files["off_declares_more_than_it_holds.off"] = "OFF\n30000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    # A blank frame with exit 0, the other bodies blanked too: NaN, beyond float range, or beyond
    # what the renderer's float arithmetic survives.
    files["nan_vertex.obj"] = "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    files["beyond_float_range.obj"] = "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
    files["out_of_range.obj"] = "v 0 0 0\nv 1 0 0\nv 0 1 1e20\nf 1 2 3\n"
    files["triangle.obj"] = TRIANGLE_OBJ
    return files


def scene(mesh, scale=None, extra_bodies=()):
    body = {"name": "b", "mesh": {"file": mesh} if scale is None else {"file": mesh, "scale": scale}}
    return json.dumps({"bodies": list(extra_bodies) + [body]}) + "\n"


def write(path, data):
    with open(path, "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def corpus_scenes():
    """name → text of every committed scene: one per mesh file, and the scale cases."""
    scenes = {}
    for name in corpus_files():
        if name != "triangle.obj":
            scenes[os.path.splitext(name)[0] + ".json"] = scene("meshes/" + name)
    # In range as written, out of range once scaled: 1e20 (beyond the renderer's ±1e18), and 1e39
    # (beyond float range: the scale itself becomes infinite).
    scenes["scale_out_of_range.json"] = scene("meshes/triangle.obj", scale=1e20)
    scenes["scale_beyond_float_range.json"] = scene("meshes/triangle.obj", scale=1e39)
    # One bad body among good ones: refused as a whole, not rendered with the others blank.
    scenes["nan_body_among_good_ones.json"] = scene("meshes/nan_vertex.obj", extra_bodies=[
        {"name": "cube", "mesh": {"primitive": "cube"}},
        {"name": "ball", "mesh": {"primitive": "sphere"}}])
    return scenes


def write_corpus():
    folder = os.path.join(HERE, "mesh")
    os.makedirs(os.path.join(folder, "meshes"), exist_ok=True)
    for name, data in corpus_files().items():
        write(os.path.join(folder, "meshes", name), data)
    for name, text in corpus_scenes().items():
        write(os.path.join(folder, name), text)


def gltf_with(**changes):
    with open(os.path.join(ASSETS, "pyramid.gltf")) as f:
        gltf = json.load(f)
    for key, value in changes.items():
        gltf[key] = value
    return gltf


def make_case(kind, out):
    """Writes case `kind` into directory `out`: scene.json naming mesh.* (and what that names)."""
    os.makedirs(out, exist_ok=True)
    mesh = "mesh.obj"
    if kind == "fifo_gltf_buffer":
        # Hung: the glTF buffer is a FIFO (assimp opened it and waited for a writer).
        gltf = gltf_with()
        gltf["buffers"][0]["uri"] = "fifo.bin"
        mesh = "mesh.gltf"
        write(os.path.join(out, mesh), json.dumps(gltf))
        os.mkfifo(os.path.join(out, "fifo.bin"))
    elif kind == "fifo_gltf_image":
        gltf = gltf_with(images=[{"uri": "fifo.png"}], textures=[{"source": 0}])
        gltf["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = {"index": 0}
        mesh = "mesh.gltf"
        write(os.path.join(out, mesh), json.dumps(gltf))
        os.mkfifo(os.path.join(out, "fifo.png"))
    elif kind == "fifo_obj_mtllib":
        # Hung: the OBJ's material library is a FIFO.
        write(os.path.join(out, mesh), "mtllib fifo.mtl\n" + TRIANGLE_OBJ)
        os.mkfifo(os.path.join(out, "fifo.mtl"))
    elif kind == "fifo_mtl_texture":
        write(os.path.join(out, mesh), "mtllib tex.mtl\nusemtl m\n" + TRIANGLE_OBJ)
        write(os.path.join(out, "tex.mtl"), "newmtl m\nKd 1 0 0\nmap_Kd fifo.png\n")
        os.mkfifo(os.path.join(out, "fifo.png"))
    elif kind == "fifo_mesh":
        os.mkfifo(os.path.join(out, mesh))
    elif kind == "symlink_loop":
        # Said "does not exist".
        os.symlink(mesh, os.path.join(out, mesh))
    elif kind == "deep_collada":
        # SIGSEGV (stack overflow in assimp's COLLADA parser): 20,000 nested <node> elements.
        depth = 20000
        mesh = "mesh.dae"
        write(os.path.join(out, mesh),
              '<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" '
              'version="1.4.1"><library_visual_scenes><visual_scene id="s">' + "<node>" * depth +
              "</node>" * depth + '</visual_scene></library_visual_scenes><scene>'
              '<instance_visual_scene url="#s"/></scene></COLLADA>')
    else:
        sys.exit(f"make_mesh_cases.py: unknown kind {kind!r}")
    write(os.path.join(out, "scene.json"), scene(mesh, extra_bodies=[
        {"name": "cube", "mesh": {"primitive": "cube"}}]))


if __name__ == "__main__":
    if sys.argv[1:] == ["corpus"]:
        write_corpus()
    elif len(sys.argv) == 3:
        make_case(sys.argv[1], sys.argv[2])
    else:
        sys.exit(__doc__)
