"""The PEP 517 build backend of `pip install .`: CMake builds the extension module and the
`dqanim` executable, and the wheel is packed here with the standard library alone, so that pip
needs nothing from an index (pyproject.toml: `requires = []`).

    python3 -m venv --system-site-packages venv && venv/bin/pip install --no-index .

The wheel holds the package (python/dqanim/*.py, dqanim/_core), the `dqanim` executable as a
script (pip installs it into the environment's bin/, executable: the command line, and the mesh
importer the package runs in a child process) and a _config.py that finds it there. Build options (pip's
--config-settings): build-dir=DIR (default build/pip; an existing configured build is reused,
only what changed is rebuilt).
"""

import base64
import hashlib
import os
import pathlib
import shutil
import stat
import subprocess
import sys
import sysconfig
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
NAME = "dqanim"


def _version():
    for line in (ROOT / "CMakeLists.txt").read_text().splitlines():
        if line.startswith("project(dqanim VERSION "):
            return line.split()[2]
    raise RuntimeError("no project version in CMakeLists.txt")


def _tag():
    """The wheel tag of this interpreter: cp311-cp311-linux_x86_64."""
    python = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = python + getattr(sys, "abiflags", "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{python}-{abi}-{platform}"


def _build(config_settings):
    settings = config_settings or {}
    build_dir = pathlib.Path(settings.get("build-dir", ROOT / "build" / "pip")).resolve()
    if not (build_dir / "CMakeCache.txt").exists():
        configure = ["cmake", "-S", str(ROOT), "-B", str(build_dir), "-G", "Ninja",
                     "-DCMAKE_BUILD_TYPE=Release", "-DDQANIM_BUILD_TESTS=OFF",
                     "-DDQANIM_BUILD_BENCHMARKS=OFF", f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True, stdout=sys.stderr)
    subprocess.run(["cmake", "--build", str(build_dir), "--target", "dqanim_python", "dqanim"],
                   check=True, stdout=sys.stderr)
    return build_dir


# The package's _config.py in a wheel: the dqanim script pip installed beside the package, in the
# scripts folder of the scheme the package is in (a venv's or the system's bin/, or ~/.local/bin
# for --user).
_CONFIG = b"""# Written by the wheel build: the dqanim executable pip installed as a script.
import os
import site
import sysconfig

_scheme = ("posix_user" if __file__.startswith(site.getusersitepackages())
           else sysconfig.get_default_scheme())
DQANIM_EXECUTABLE = os.path.join(sysconfig.get_path("scripts", _scheme), "dqanim")
"""


def _record_line(path, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{path},sha256={digest},{len(data)}"


def _metadata(version):
    readme = "Rigid-body kinematics with dual quaternions, motion polynomials and an offscreen " \
             "renderer (see docs/python.md)."
    return (f"Metadata-Version: 2.1\nName: {NAME}\nVersion: {version}\n"
            f"Summary: {readme}\nRequires-Python: >=3.9\nRequires-Dist: numpy\n")


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    build_dir = _build(config_settings)
    version, tag = _version(), _tag()
    package = build_dir / "python" / NAME
    wheel = pathlib.Path(wheel_directory) / f"{NAME}-{version}-{tag}.whl"
    dist_info = f"{NAME}-{version}.dist-info"
    records = []
    with zipfile.ZipFile(wheel, "w", zipfile.ZIP_DEFLATED) as archive:
        def add(name, data, executable=False):
            info = zipfile.ZipInfo(name, date_time=(2020, 1, 1, 0, 0, 0))
            # the file type bits too: pip makes a file executable only when S_ISREG(mode)
            info.external_attr = (stat.S_IFREG | (0o755 if executable else 0o644)) << 16
            info.compress_type = zipfile.ZIP_DEFLATED
            archive.writestr(info, data)
            records.append(_record_line(name, data))

        for file in sorted(package.iterdir()):
            if file.is_file() and file.name != "_config.py" and not file.name.endswith(".pyc"):
                add(f"{NAME}/{file.name}", file.read_bytes())
        add(f"{NAME}-{version}.data/scripts/dqanim", (build_dir / "tools" / "dqanim").read_bytes(),
            executable=True)
        add(f"{NAME}/_config.py", _CONFIG)
        add(f"{dist_info}/METADATA", _metadata(version).encode())
        add(f"{dist_info}/WHEEL", (f"Wheel-Version: 1.0\nGenerator: dqanim_build\n"
                                   f"Root-Is-Purelib: false\nTag: {tag}\n").encode())
        records.append(f"{dist_info}/RECORD,,")
        archive.writestr(f"{dist_info}/RECORD", "\n".join(records) + "\n")
    return wheel.name


def get_requires_for_build_wheel(config_settings=None):
    return []
