"""`pip install .` offline: the in-tree build backend (python/build_backend) packs the build's
extension and executable into a wheel that pip installs into a venv with no index at all."""

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_pip_installs_the_package_into_a_venv_without_an_index(tmp_path, cli):
    build_dir = os.environ.get("DQANIM_BUILD_DIR")
    if not build_dir:
        pytest.skip("DQANIM_BUILD_DIR is not set (ctest sets it to the build under test)")
    venv = tmp_path / "venv"
    made = subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv],
                          capture_output=True, text=True)
    if made.returncode != 0 or not (venv / "bin" / "pip").exists():
        pytest.skip(f"no venv with pip (Debian python3-venv, python3-pip): {made.stderr.strip()}")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "DQANIM_EXECUTABLE")}
    env["PIP_NO_INDEX"] = "1"  # nothing from the network, ever
    installed = subprocess.run([venv / "bin" / "pip", "install", "--no-index",
                                "--config-settings", f"build-dir={build_dir}", ROOT],
                               capture_output=True, text=True, env=env, cwd=tmp_path)
    assert installed.returncode == 0, installed.stdout + installed.stderr
    assert (venv / "bin" / "dqanim").stat().st_mode & 0o111  # the command line, executable
    code = ("import sys, dqanim; s = dqanim.load_scene(sys.argv[1]); "
            "s.write_frame(40, sys.argv[2]); print(dqanim.__file__); "
            "print(dqanim._scene._mesh_helper())")
    out = subprocess.run([venv / "bin" / "python", "-c", code,
                          ROOT / "scenes/mesh_keyframes.json", tmp_path / "py.png"],
                         capture_output=True, text=True, env=env, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    package, helper = out.stdout.splitlines()
    assert package.startswith(str(venv)) and helper == str(venv / "bin" / "dqanim")
    cli("render", "scenes/mesh_keyframes.json", "--frames", "40:40", "-o", tmp_path / "cli", "-q")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli" / "frame_0040.png").read_bytes()
