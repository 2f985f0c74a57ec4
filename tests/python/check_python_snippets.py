#!/usr/bin/python3
"""Every ```python block of README.md and docs/*.md runs as written, each in a fresh interpreter in
a scratch folder holding copies of the source tree's scenes/ and assets/ (so that the paths of
the examples resolve and what they write stays out of the tree); a block preceded by
`<!-- snippet: skip -->` is skipped.

Usage: check_python_snippets.py SOURCE_DIR   (PYTHONPATH names the package of the build)
Prints each failing block with its page and line and exits 1; 0 when all run.
"""
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

BLOCK = re.compile(r"(<!-- snippet: skip -->\s*\n)?```python\n(.*?)```", re.S)


def blocks(page):
    text = page.read_text(encoding="utf-8")
    for match in BLOCK.finditer(text):
        if match.group(1):
            continue
        yield text.count("\n", 0, match.start(2)) + 1, match.group(2)


def main():
    root = pathlib.Path(sys.argv[1])
    pages = [root / "README.md", *sorted((root / "docs").glob("*.md"))]
    failures = ran = 0
    scratch = pathlib.Path(tempfile.mkdtemp(prefix="dqanim-snippets-"))
    for name in ("scenes", "assets"):
        shutil.copytree(root / name, scratch / name)
    for page in pages:
        for line, code in blocks(page):
            ran += 1
            result = subprocess.run([sys.executable, "-c", code], cwd=scratch, capture_output=True,
                                    text=True, timeout=300)
            if result.returncode != 0:
                failures += 1
                print(f"{page.relative_to(root)}:{line}: the block fails:\n{result.stderr}")
    shutil.rmtree(scratch)
    print(f"{ran} Python blocks, {failures} failing")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
