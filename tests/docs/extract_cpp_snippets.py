#!/usr/bin/env python3
"""The C++ examples of the documentation as source files, for the compiler.

usage: extract_cpp_snippets.py OUT_DIR PAGE...

Reads the fenced ```cpp blocks of each Markdown PAGE (README.md and docs/*.md) and writes one
OUT_DIR/<page>_<line>.cpp per block; prints their paths separated by ';' (tests/docs/
CMakeLists.txt compiles them, test docs.cpp_snippets_compile). The line before a block's fence
says what it is:
- nothing (or any other line): a complete program, compiled as it is;
- `<!-- snippet: fragment -->`: statements, compiled as the body of a function; its #include
  lines go above the function. Everything it uses must be declared by it or by what it includes:
  a fragment shows the calls of a task, not a program around them;
- `<!-- snippet: skip -->`: not compiled (pseudo-code, or an example of an error).
Each file starts with a #line directive, so the compiler's messages name the page and the line
of the block (README.md:57: error: …). A file is rewritten only when its text changes, and files
of blocks that are gone are removed.
"""
import os
import re
import sys

FENCE = re.compile(r"^```\s*(\S*)\s*$")
MARK = re.compile(r"^<!--\s*snippet:\s*(fragment|skip)\s*-->\s*$")
INCLUDE = re.compile(r"^\s*#\s*include\b")


def cpp_blocks(path):
    """(first line number, kind, lines) of each ```cpp block of the page."""
    blocks, previous = [], ""
    language, start, lines, kind = None, 0, [], None
    with open(path, encoding="utf-8") as page:
        for number, line in enumerate(page, 1):
            fence = FENCE.match(line)
            if language is None and fence:
                language, start, lines = fence.group(1), number + 1, []
                mark = MARK.match(previous)
                kind = mark.group(1) if mark else "program"
            elif language is not None and fence and not fence.group(1):
                if language in ("cpp", "c++"):
                    blocks.append((start, kind, lines))
                language = None
            elif language is not None:
                lines.append(line)
            if line.strip():
                previous = line
    return blocks


def source(page, start, kind, lines):
    head = [f"// {os.path.basename(page)}:{start}, extracted by tests/docs/extract_cpp_snippets.py"
            " (edit the page, not this file).\n"]
    where = f'#line {start} "{page}"\n'
    if kind == "program":
        return "".join(head + [where] + lines)
    includes = [line if INCLUDE.match(line) else "\n" for line in lines]
    body = ["\n" if INCLUDE.match(line) else line for line in lines]
    return "".join(head + [where] + includes + ["[[maybe_unused]] static void documentedSnippet() {\n",
                                                 where] + body + ["}\n"])


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    out_dir, pages = argv[1], argv[2:]
    os.makedirs(out_dir, exist_ok=True)
    written = []
    for page in sorted(pages):
        stem = re.sub(r"[^A-Za-z0-9]+", "_", os.path.splitext(os.path.basename(page))[0])
        for start, kind, lines in cpp_blocks(page):
            if kind == "skip":
                continue
            path = os.path.join(out_dir, f"{stem}_{start}.cpp")
            text = source(os.path.abspath(page), start, kind, lines)
            old = open(path, encoding="utf-8").read() if os.path.exists(path) else None
            if old != text:
                with open(path, "w", encoding="utf-8") as out:
                    out.write(text)
            written.append(path)
    for name in os.listdir(out_dir):
        path = os.path.join(out_dir, name)
        if name.endswith(".cpp") and path not in written:
            os.remove(path)
    print(";".join(written), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
