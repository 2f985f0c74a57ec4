#!/usr/bin/env python3
"""The installed headers are exactly the modules' lists, and include only each other.

usage: check_installed_headers.py SOURCE_DIR LIST [--install CMAKE BUILD_DIR WORK_DIR]

LIST has a line "MODULE dqanim/MODULE/HEADER" per public header, as the modules' CMakeLists.txt
name them (dqanim_install_module(... HEADERS ...), cmake/DqanimInstall.cmake writes the file).
Checks, naming each file that breaks one:
1. every header under MODULE/include/ is in MODULE's list, and every listed header is there (a
   header that is not public belongs in MODULE/src/dqanim/MODULE/);
2. no header is both under include/ and under src/dqanim/ (the same include path twice);
3. a public header includes (`#include "dqanim/..."` or `<dqanim/...>`) public headers only — an
   internal one is not installed, so a user's compile of the public one would fail;
4. with --install: `CMAKE --install BUILD_DIR --prefix WORK_DIR/prefix` writes exactly the
   listed headers under include/, nothing more or less.
Exit 0 when all hold, 1 otherwise (each problem on a line "FILE[:LINE]: what").
"""
import os
import re
import shutil
import subprocess
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*[<"](dqanim/[^>"]+)[>"]')
HEADER_SUFFIXES = (".hpp", ".h")


def read_list(path):
    """{module: set of "dqanim/module/header"} from the list file."""
    modules = {}
    with open(path, encoding="utf-8") as lines:
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            module, header = line.split()
            if not header.startswith(f"dqanim/{module}/"):
                sys.exit(f"{path}:{number}: {header} is not under dqanim/{module}/")
            modules.setdefault(module, set()).add(header)
    return modules


def headers_under(root):
    """Every header file under `root`, as paths relative to it."""
    found = set()
    for directory, _, names in os.walk(root):
        for name in names:
            if name.endswith(HEADER_SUFFIXES):
                found.add(os.path.relpath(os.path.join(directory, name), root))
    return found


def check_sources(source_dir, modules):
    problems = []
    public = set().union(*modules.values())
    for module, listed in sorted(modules.items()):
        include = os.path.join(source_dir, module, "include")
        internal = os.path.join(source_dir, module, "src")
        present = headers_under(include)
        for header in sorted(present - listed):
            problems.append(f"{module}/include/{header}: not in the HEADERS of "
                            f"{module}/CMakeLists.txt (list it to install it, or move it to "
                            f"{module}/src/{header} if it is internal)")
        for header in sorted(listed - present):
            problems.append(f"{module}/CMakeLists.txt: lists {header}, which is not in "
                            f"{module}/include/")
        for header in sorted(present & headers_under(internal)):
            problems.append(f"{module}/src/{header}: also in {module}/include/ (one include "
                            f"path, two files)")
        for header in sorted(present & listed):
            path = os.path.join(include, header)
            with open(path, encoding="utf-8", errors="replace") as text:
                for number, line in enumerate(text, 1):
                    match = INCLUDE.match(line)
                    if match and match.group(1) not in public:
                        target = match.group(1)
                        where = target.split("/")[1]
                        hint = (f"internal: {where}/src/{target}"
                                if os.path.exists(os.path.join(source_dir, where, "src", target))
                                else "no public header of that name")
                        problems.append(f"{module}/include/{header}:{number}: includes {target}, "
                                        f"which is not installed ({hint})")
    return problems


def check_install(cmake, build_dir, work_dir, modules):
    prefix = os.path.join(work_dir, "prefix")
    shutil.rmtree(work_dir, ignore_errors=True)
    os.makedirs(work_dir)
    run = subprocess.run([cmake, "--install", build_dir, "--prefix", prefix],
                         capture_output=True, text=True)
    if run.returncode != 0:
        return [f"{build_dir}: cmake --install failed:\n{run.stdout}{run.stderr}"]
    installed = headers_under(os.path.join(prefix, "include"))
    listed = set().union(*modules.values())
    problems = [f"{prefix}/include/{h}: installed, but in no module's HEADERS"
                for h in sorted(installed - listed)]
    problems += [f"{prefix}/include/{h}: listed, but not installed" for h in sorted(listed - installed)]
    lines = 0
    for header in installed:
        with open(os.path.join(prefix, "include", header), encoding="utf-8") as text:
            lines += sum(1 for _ in text)
    print(f"installed {len(installed)} headers, {lines} lines, under {prefix}/include")
    return problems


def main(argv):
    if len(argv) not in (3, 7) or (len(argv) == 7 and argv[3] != "--install"):
        print(__doc__, file=sys.stderr)
        return 2
    source_dir, list_path = argv[1], argv[2]
    modules = read_list(list_path)
    if not modules:
        print(f"{list_path}: no headers listed")
        return 1
    problems = check_sources(source_dir, modules)
    if len(argv) == 7:
        problems += check_install(argv[4], argv[5], argv[6], modules)
    for problem in problems:
        print(problem)
    count = sum(len(headers) for headers in modules.values())
    print(f"{count} public headers in {len(modules)} modules; {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
