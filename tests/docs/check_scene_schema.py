#!/usr/bin/env python3
"""Every example scene validates against docs/scene.schema.json, and the schema refuses bad ones.

usage: check_scene_schema.py SOURCE_DIR [DQANIM]

Checks, with python3-jsonschema (Draft 2020-12):
- the schema itself (Draft202012Validator.check_schema), that every key of the root and of every
  `$defs` object has a "description", and that every "default" is valid where it stands;
- that every scene in scenes/, tests/scene/good/ and tests/golden/ (JSON files, comments allowed)
  and every fenced scene, motion and mesh example of README.md and docs/*.md (as
  check_doc_examples.py reads them) validates;
- that each scene of BAD below (an unknown key, a wrong type, a bad choice, two forms at once, …)
  is refused by the schema and, when DQANIM is given, by the parser (`dqanim poses` exits 2).
Prints "FILE: POINTER: MESSAGE" for each failure and exits 1 when there is any.
"""
import glob
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from check_doc_examples import as_scene, fenced_blocks, strip_comments  # noqa: E402

try:
    from jsonschema import Draft202012Validator
except ImportError as e:  # jsonschema older than 4.0 has no Draft 2020-12
    sys.exit(f"python3-jsonschema with Draft202012Validator is needed: {e}")


def body(**fields):
    return dict({"name": "b", "mesh": {"primitive": "cube"}}, **fields)


def scene(**fields):
    return dict({"bodies": [body()]}, **fields)


def motion(**fields):
    return scene(bodies=[body(motion=fields)])


# Scenes both the schema and the parser refuse: (what is wrong, scene).
BAD = [
    ("unknown top-level key", {"outptu": {}, "bodies": []}),
    ("unknown camera key", scene(camera={"zoom": 2})),
    ("key of another primitive", scene(bodies=[body(mesh={"primitive": "cube", "radius": 1})])),
    ("unknown helix key", motion(type="helix", gamma=1)),
    ("unknown key in a key", motion(type="keyframes", keys=[{"time": 0, "scale": 2}])),
    ("unknown rotation key", motion(type="static", rotation={"axis": [0, 0, 1], "angle": 1})),
    ("unknown mesh_offset key", scene(bodies=[body(mesh_offset={"shift": [1, 0, 0]})])),
    ("boolean as a string", scene(ground="yes")),
    ("fractional width", scene(output={"width": 640.5})),
    ("colour of two numbers", scene(bodies=[body(color=[1, 0])])),
    ("$schema not a string", scene(**{"$schema": 1})),
    ("bodies missing", {"ambient": 0.3}),
    ("motion type typo", motion(type="helx")),
    ("projection typo", scene(camera={"projection": "fisheye"})),
    ("samples 2", scene(output={"samples": 2})),
    ("opacity above 1", scene(bodies=[body(opacity=1.5)])),
    ("zero helix period", motion(type="helix", T=0)),
    ("more than 8 lights", scene(lights=[{"direction": [0, 0, -1]}] * 9)),
    ("zero light direction", scene(lights=[{"direction": [0, 0, 0]}])),
    ("fov_deg with orthographic", scene(camera={"projection": "orthographic", "fov_deg": 30})),
    ("ortho_height with perspective", scene(camera={"ortho_height": 3})),
    ("two pose forms", motion(type="static", translation=[1, 0, 0],
                              matrix4=[[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])),
    ("two rotation forms", motion(type="static", rotation={"axis": [0, 0, 1], "angle_deg": 90,
                                                           "quaternion": [1, 0, 0, 0]})),
    ("both angles", motion(type="static", rotation={"axis": [0, 0, 1], "angle_deg": 90,
                                                    "angle_rad": 1})),
    ("angle without axis", motion(type="static", rotation={"angle_deg": 90})),
    ("zero quaternion", motion(type="static", rotation={"quaternion": [0, 0, 0, 0]})),
    ("translation with sclerp", motion(type="keyframes", translation="lagrange",
                                       keys=[{"time": 0}])),
    ("no keys", motion(type="keyframes", keys=[])),
    ("coefficients and factors", motion(type="motion_polynomial",
                                        coefficients=[[1] + [0] * 7, [0, 1] + [0] * 6],
                                        factors=[[0, 1] + [0] * 6])),
    ("parameter typo", motion(type="motion_polynomial", factors=[[0, 1] + [0] * 6],
                              parameter="whole")),
    ("file and primitive", scene(bodies=[body(mesh={"file": "a.obj", "primitive": "cube"})])),
    ("screw_axis on a helix", scene(bodies=[body(screw_axis=True, motion={"type": "helix"})])),
]


def schema_self_checks(schema, failures):
    """check_schema, a description on every object key, every default valid where it stands."""
    Draft202012Validator.check_schema(schema)
    objects = [("", schema)] + [(f"/$defs/{n}", d) for n, d in schema["$defs"].items()]
    for pointer, definition in objects:
        for key, prop in definition.get("properties", {}).items():
            if "description" not in prop:
                failures.append(f"docs/scene.schema.json: {pointer}/properties/{key}: "
                                "no description")

    def walk(node, pointer):
        if isinstance(node, dict):
            if "default" in node:
                local = dict(node, **{"$defs": schema["$defs"]})
                for error in Draft202012Validator(local).iter_errors(node["default"]):
                    failures.append(f"docs/scene.schema.json: {pointer}/default: {error.message}")
            for key, value in node.items():
                if key not in ("default", "const", "enum"):
                    walk(value, f"{pointer}/{key}")
        elif isinstance(node, list):
            for i, value in enumerate(node):
                walk(value, f"{pointer}/{i}")
    walk(schema, "")


def example_scenes(source):
    """(where, scene value) of every example scene file and documentation example."""
    files = []
    for pattern in ("scenes/*.json", "tests/scene/good/*.json", "tests/golden/**/*.json"):
        files += sorted(glob.glob(os.path.join(source, pattern), recursive=True))
    for path in files:
        with open(path, encoding="utf-8") as f:
            yield os.path.relpath(path, source), json.loads(strip_comments(f.read()))
    docs = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(source, "docs"))
                                  if f.endswith(".md"))
    for name in docs:
        for line, language, text in fenced_blocks(os.path.join(source, name)):
            if language in ("json", "jsonc"):
                text = as_scene(text, source)
                if text is not None:
                    yield f"{name}:{line}", json.loads(strip_comments(text))


def refused_by_parser(dqanim, value, scratch):
    path = os.path.join(scratch, "bad.json")
    with open(path, "w", encoding="utf-8") as f:
        json.dump(value, f)
    r = subprocess.run([dqanim, "poses", path, "--frames", "0"], capture_output=True, text=True,
                       cwd=scratch)
    return r.returncode == 2, r.stderr.strip()


def main():
    source = sys.argv[1]
    dqanim = sys.argv[2] if len(sys.argv) > 2 else None
    with open(os.path.join(source, "docs/scene.schema.json"), encoding="utf-8") as f:
        schema = json.load(f)
    failures = []
    schema_self_checks(schema, failures)
    validator = Draft202012Validator(schema)
    validated = 0
    for where, value in example_scenes(source):
        validated += 1
        for error in validator.iter_errors(value):
            pointer = "".join(f"/{p}" for p in error.absolute_path)
            failures.append(f"{where}: {pointer}: {error.message}")
    with tempfile.TemporaryDirectory() as scratch:
        refused = 0
        for what, value in BAD:
            if validator.is_valid(value):
                failures.append(f"BAD '{what}': the schema accepts {json.dumps(value)}")
            else:
                refused += 1
            if dqanim:
                parser_refused, message = refused_by_parser(dqanim, value, scratch)
                if not parser_refused:
                    failures.append(f"BAD '{what}': the parser does not refuse it ({message})")
    for failure in failures:
        print(failure)
    print(f"{validated} scenes validated, {refused} of {len(BAD)} bad scenes refused by the "
          f"schema, {len(failures)} failures")
    return 1 if failures or validated == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
