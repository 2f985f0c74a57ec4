#!/usr/bin/env python3
"""Checks every include of dqanim's modules against the table in docs/layers.txt.

Usage: check_layers.py SOURCE_DIR [TABLE]

A module's files are those under its folder (tools/cli/ for `cli`); the tests under
tests/<folder>/ belong to the module they test (TEST_MODULES below) and may also include the test
frameworks and tests/ support headers. An include of `dqanim/<module>/...` (or the CLI's `cli/...`)
is allowed when <module> is the file's own or is in its row; a third-party include is allowed when
its library is in the row. Headers of the C and C++ standard libraries and of POSIX are always
allowed. Each violation is printed as FILE:LINE: what and why; the exit status is 1 when there is
any, 0 otherwise, 2 on a malformed table.
"""
import os
import re
import sys

MODULE_DIRS = {
    "common": "common", "policy": "policy", "kinematics": "kinematics", "image": "image", "renderer": "renderer",
    "scene": "scene", "preview": "preview", "mechanism": "mechanism", "cli": "tools/cli",
    "python": "python",
}
# tests/<folder> → the module whose rules its files follow
TEST_MODULES = {
    "policy": "policy", "kinematics": "kinematics", "polynomial": "kinematics", "stress": "kinematics",
    "image": "image", "renderer": "renderer", "scene": "scene", "preview": "preview",
    "mechanism": "mechanism", "cli": "cli", "bad_inputs": "cli", "fuzz": "cli", "benchmarks": "cli", "golden": "cli",
}
TEST_FRAMEWORKS = ("gtest", "gmock", "benchmark")
# Peers that a test folder measures or checks against, beside its module's own libraries.
TEST_PEERS = {"benchmarks": ("stb",), "mechanism": ("urdfdom",)}
# Third-party libraries by the first path component (or the file name) of their headers.
THIRD_PARTY = {
    "Eigen": ("Eigen/", "unsupported/Eigen/"),
    "spng": ("spng.h",), "zlib": ("zlib.h",), "libdeflate": ("libdeflate.h",),
    "GL": ("GL/",), "EGL": ("EGL/", "KHR/"), "glad": ("glad/",), "glm": ("glm/",),
    "assimp": ("assimp/",), "nlohmann": ("nlohmann/",), "CLI": ("CLI/",),
    "gtest": ("gtest/",), "gmock": ("gmock/",), "benchmark": ("benchmark/",),
    "stb": ("stb_", "stb/"), "tinygltf": ("tiny_gltf.h",), "gmp": ("gmpxx.h", "gmp.h"),
    "urdfdom": ("urdf_parser/", "urdf_model/", "urdf_world/", "console_bridge/"),
    "pybind11": ("pybind11/",),
}
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_SUFFIXES = (".hpp", ".cpp", ".h", ".c")


def read_table(path):
    rows = {}
    with open(path, encoding="utf-8") as table:
        for number, line in enumerate(table, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            cells = [cell.strip() for cell in line.split("|")]
            if len(cells) != 3 or cells[0] not in MODULE_DIRS:
                sys.exit(f"{path}:{number}: expected 'module | modules | libraries' "
                         f"with a module of {sorted(MODULE_DIRS)}, got {line!r}")
            ours, theirs = cells[1].split(), cells[2].split()
            for name in ours:
                if name not in MODULE_DIRS:
                    sys.exit(f"{path}:{number}: unknown module {name!r}")
            for name in theirs:
                if name not in THIRD_PARTY:
                    sys.exit(f"{path}:{number}: unknown library {name!r}")
            rows[cells[0]] = (set(ours) | {cells[0]}, set(theirs))
    missing = set(MODULE_DIRS) - set(rows)
    if missing:
        sys.exit(f"{path}: no row for {sorted(missing)}")
    return rows


def library_of(header):
    for name, prefixes in THIRD_PARTY.items():
        if any(header == p or header.startswith(p) for p in prefixes):
            return name
    return None


def module_of_include(header):
    parts = header.split("/")
    if len(parts) >= 3 and parts[0] == "dqanim" and parts[1] in MODULE_DIRS:
        return parts[1]
    if parts[0] == "cli" and len(parts) == 2:
        return "cli"
    return None


def files_with_modules(source_dir):
    """(path, module, extra libraries) for every source file of a module's or a test's folder."""
    for module, folder in MODULE_DIRS.items():
        for root, _, names in os.walk(os.path.join(source_dir, folder)):
            for name in sorted(names):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(root, name), module, ()
    tests = os.path.join(source_dir, "tests")
    for folder, module in TEST_MODULES.items():
        for root, _, names in os.walk(os.path.join(tests, folder)):
            for name in sorted(names):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(root, name), module, TEST_FRAMEWORKS + TEST_PEERS.get(folder, ())


def check(source_dir, rows):
    violations = []
    for path, module, extra in files_with_modules(source_dir):
        ours, theirs = rows[module]
        shown = os.path.relpath(path, source_dir)
        with open(path, encoding="utf-8", errors="replace") as source:
            for number, line in enumerate(source, 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                header = match.group(2)
                target = module_of_include(header)
                where = f"{shown}:{number}"
                if target is not None:
                    if target not in ours:
                        violations.append(
                            f"{where}: {module} may not include {target} ({header}); "
                            f"docs/layers.txt allows {module} to include "
                            f"{', '.join(sorted(ours - {module})) or 'no other module'}")
                    continue
                library = library_of(header)
                if library is None:
                    continue  # the standard library, POSIX, or a header of the file's own folder
                if library in theirs or library in extra:
                    continue
                violations.append(f"{where}: {module} may not use {library} ({header}); "
                                  f"docs/layers.txt allows {', '.join(sorted(theirs)) or 'none'}")
    return violations


def main(argv):
    if len(argv) not in (2, 3):
        print(__doc__, file=sys.stderr)
        return 2
    source_dir = argv[1]
    table = argv[2] if len(argv) == 3 else os.path.join(source_dir, "docs", "layers.txt")
    violations = check(source_dir, read_table(table))
    for violation in violations:
        print(violation)
    if violations:
        print(f"{len(violations)} include(s) break the layering of {table}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
