#!/usr/bin/env python3
"""The API reference builds without a warning.

usage: check_doxygen.py SOURCE_DIR WORK_DIR

Runs Doxygen on docs/Doxyfile (the installed headers and docs/api.md) from SOURCE_DIR with its
output in WORK_DIR, as `tools/dqanim docs` does, then reads the warning log: every warning — an
unknown command, a broken HTML tag, a link Doxygen cannot resolve, in a public header or the main
page — is printed as Doxygen wrote it (FILE:LINE: warning: …) and fails the test. Exits 77 (the
test is skipped) when doxygen is not installed (Debian's `doxygen`, tools/debian-packages.txt).
"""
import os
import shutil
import subprocess
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    source_dir, work_dir = argv[1], argv[2]
    doxygen = shutil.which("doxygen")
    if doxygen is None:
        print("skipped: doxygen is not installed (apt-get install doxygen)")
        return 77
    shutil.rmtree(work_dir, ignore_errors=True)
    os.makedirs(work_dir)
    env = dict(os.environ, DQANIM_DOCS_DIR=work_dir)
    run = subprocess.run([doxygen, os.path.join("docs", "Doxyfile")], cwd=source_dir, env=env,
                         capture_output=True, text=True)
    if run.returncode != 0:
        print(f"doxygen failed ({run.returncode}):\n{run.stdout}{run.stderr}")
        return 1
    index = os.path.join(work_dir, "html", "index.html")
    if not os.path.isfile(index):
        print(f"doxygen wrote no {index}")
        return 1
    with open(os.path.join(work_dir, "warnings.log"), encoding="utf-8", errors="replace") as log:
        warnings = list(dict.fromkeys(line.rstrip() for line in log if line.strip()))
    for warning in warnings:
        print(warning)
    print(f"{len(warnings)} warnings; the reference is {index}")
    return 1 if warnings else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
