"""No argument crashes the interpreter: every public call with hostile values raises a dqanim.Error
(or a TypeError from the binding's argument check) or returns; the resource policy applies."""

import json
import os
import subprocess
import sys
import textwrap

import pytest

# Run in a child interpreter: a crash there is a negative exit status, not a lost test run.
CALLS = textwrap.dedent(r'''
    import numpy as np, dqanim, sys
    I = [1, 0, 0, 0, 0, 0, 0, 0]
    big = [1e308] * 8
    values = [None, "x", [], [[]], np.zeros((0, 8)), np.full(8, np.nan), np.full(8, np.inf), big,
              np.zeros((2, 3, 8)), np.zeros(8, dtype=np.complex128), {"a": 1}, -1, 2**70]
    calls = []
    for v in values:
        calls += [lambda v=v: dqanim.sclerp(v, I, 0.5), lambda v=v: dqanim.sclerp(I, I, v),
                  lambda v=v: dqanim.slerp(v, [1, 0, 0, 0], 0.5), lambda v=v: dqanim.normalize(v),
                  lambda v=v: dqanim.DualQuaternion(v), lambda v=v: dqanim.DualQuaternion.from_matrix(v),
                  lambda v=v: dqanim.DualQuaternion.exp(v),
                  lambda v=v: dqanim.DualQuaternion.from_rotation_translation(v, [0, 0, 0]),
                  lambda v=v: dqanim.KeyframeTrack([0, 1], v),
                  lambda v=v: dqanim.KeyframeTrack(v, [I, I]),
                  lambda v=v: dqanim.helix(1, 1, 1).poses(v),
                  lambda v=v: dqanim.helix(v, 1, 1),
                  lambda v=v: dqanim.factor(v), lambda v=v: dqanim.design(v),
                  lambda v=v: dqanim.diff(v, v), lambda v=v: dqanim.load_scene(v),
                  lambda v=v: dqanim.Image(np.zeros((4, 4, 3), np.uint8)).save(v)]
    q = dqanim.DualQuaternion(big)
    calls += [q.normalized, q.inverted, q.log, q.matrix, q.screw, lambda: q ** 0.5,
              lambda: q.transform([1, 2, 3]), dqanim.DualQuaternion([0] * 8).normalized,
              lambda: dqanim.factor([[0] * 8] * 70), lambda: dqanim.factor([[1e308] * 8] * 3),
              lambda: dqanim.factor([[0, 0, 0, 0, 0, 0, 0, 0], [1, 0, 0, 0, 0, 0, 0, 0]]),
              lambda: dqanim.design([big, big, big]), lambda: dqanim.design([I, I, I]),
              lambda: dqanim.KeyframeTrack([0, 1], [I, [-1, 0, 0, 0, 0, 0, 0, 0]],
                                           interpolation="nlerp", shortest_path=False).poses(0.5)]
    scene = dqanim.load_scene({"output": {"width": 16, "height": 16, "frames": 2},
                               "bodies": [{"name": "a", "mesh": {"primitive": "cube"}}]})
    for v in (None, -1, 2, 2**40, "0", np.nan):
        calls += [lambda v=v: scene.render(v), lambda v=v: scene.poses(frames=[v]),
                  lambda v=v: scene.poses(times=[v]), lambda v=v: scene.strobe(v),
                  lambda v=v: scene.sheet(v, v), lambda v=v: scene.render(0, size=(v, v)),
                  lambda v=v: scene.render_frames("/nonexistent/x", frames=v, progress=False)]
    calls += [lambda: scene.poses(times=[np.inf]), lambda: scene.export_gltf("/"),
              lambda: scene.write_frame(0, "/")]
    ok = raised = 0
    for i, call in enumerate(calls):
        try:
            call()
            ok += 1
        except (dqanim.Error, dqanim.RenderError, TypeError, OverflowError, IndexError):
            raised += 1
    print(ok, raised)
''')


def test_hostile_arguments_raise_and_never_crash(gl, tmp_path):
    # In a scratch folder: some hostile values are file names that a call may write ("x").
    result = subprocess.run([sys.executable, "-c", CALLS], capture_output=True, text=True,
                            env=os.environ, timeout=300, cwd=tmp_path)
    assert result.returncode == 0, f"exit {result.returncode}: {result.stderr[-2000:]}"
    ok, raised = map(int, result.stdout.split())
    assert raised > 200 and ok > 0, result.stdout


def test_the_resource_policy_of_the_environment_applies(tmp_path):
    env = dict(os.environ, DQANIM_LIMIT_IMAGE_PIXELS="1000")
    code = ("import dqanim\ntry:\n    dqanim.load_scene('scenes/helix_cube.json')\n"
            "except dqanim.Error as e:\n    print(e)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         cwd=os.environ.get("DQANIM_SOURCE_DIR", "."))
    assert "image_pixels" in out.stdout or "DQANIM_LIMIT_IMAGE_PIXELS" in out.stdout, out
    bad = dict(os.environ, DQANIM_LIMIT_IMAGE_PIXEL="5")
    out = subprocess.run([sys.executable, "-c", "import dqanim; dqanim.sclerp([1,0,0,0,0,0,0,0]*1, "
                          "[1,0,0,0,0,0,0,0], 0.5); dqanim.factor([[1,0,0,0,0,0,0,0]])"],
                         capture_output=True, text=True, env=bad)
    assert "did you mean 'image_pixels'" in out.stderr and "dqanim.Error" in out.stderr, out
