"""Shared fixtures of the Python package's tests: the package under test (build/PRESET/python on
PYTHONPATH, set by ctest), the `dqanim` executable they compare with, and the source tree."""

import json
import os
import pathlib
import subprocess
import threading

import pytest

import dqanim

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def cli():
    """Runs `dqanim ARGS...` (the executable of the same build) and returns the CompletedProcess."""
    executable = os.environ.get("DQANIM_EXECUTABLE") or dqanim._scene._mesh_helper()
    if not executable:
        pytest.skip("no dqanim executable beside the package (DQANIM_EXECUTABLE unset)")

    def run(*args, check=True, cwd=SOURCE_DIR):
        result = subprocess.run([executable, *map(str, args)], cwd=cwd, capture_output=True)
        if check and result.returncode != 0:
            raise AssertionError(f"dqanim {' '.join(map(str, args))} exited "
                                 f"{result.returncode}: {result.stderr.decode()}")
        return result

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """The JSON that `dqanim ARGS...` prints, as Python values."""

    def run(*args, **kwargs):
        return json.loads(cli(*args, **kwargs).stdout)

    return run


_GL = {}


@pytest.fixture
def gl(source_dir):
    """Skips a test where no GL context can be made at all (the renderer's own message)."""
    if "error" not in _GL:
        try:
            dqanim.load_scene(source_dir / "scenes/helix_cube.json", size=(16, 16)).render(0)
            _GL["error"] = None
        except dqanim.RenderError as e:
            if "No OpenGL context" not in str(e):
                raise  # any other failure of the renderer fails the test
            _GL["error"] = str(e)
    if _GL["error"] is not None:
        pytest.skip(f"no GL context: {_GL['error']}")


@pytest.fixture
def ticks_during():
    """How often a pure-Python thread ran its loop while call() was under way: many where the call
    releases the GIL, next to none where it holds it."""

    def measure(call):
        ticks = []
        stop = threading.Event()

        def count():
            while not stop.is_set():
                ticks.append(1)

        counter = threading.Thread(target=count)
        counter.start()
        try:
            before = len(ticks)
            call()
            return len(ticks) - before
        finally:
            stop.set()
            counter.join()

    return measure
