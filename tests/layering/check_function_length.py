#!/usr/bin/env python3
"""Fails when a function in the given folders is longer than the limit.

Usage: check_function_length.py SOURCE_DIR LIMIT FOLDER...

A function is a brace block opened right after a parameter list — `name(...) {`, also with
`const`, `noexcept`, `override`, `mutable` or a trailing return type between — whose name is not a
control keyword. Its length counts the lines from the one holding the name to the closing brace.
Lambdas count toward the function that holds them (a reader holds both at once), and a function
nested in a class body is measured on its own. Comments and string literals are ignored.
Prints FILE:LINE: NAME is N lines (limit L) for each and exits 1 when any is found.
"""
import os
import re
import sys

CONTROL = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof",
           "static_assert", "noexcept", "requires"}
SUFFIXES = (".cpp", ".hpp", ".h", ".cc")


def strip(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j == -1 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j == -1 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end == -1 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


SIGNATURE_TAIL = re.compile(
    r"\)\s*(?:const\s*|noexcept(?:\([^)]*\))?\s*|override\s*|final\s*|mutable\s*|&\s*|&&\s*)*"
    r"(?:->\s*[\w:<>,\s*&]+)?\s*$")


def function_name(before):
    """The name of the function whose body opens after `before`, or None."""
    m = SIGNATURE_TAIL.search(before)
    if not m:
        return None
    depth, i = 0, m.start()
    while i >= 0:  # back to the '(' that opens the parameter list
        if before[i] == ")":
            depth += 1
        elif before[i] == "(":
            depth -= 1
            if depth == 0:
                break
        i -= 1
    if i < 0:
        return None
    head = before[:i].rstrip()
    if head.endswith("]"):
        return None  # a lambda: part of the enclosing function
    name = re.search(r"([~\w:]+(?:operator\s*\S+)?)\s*$", head)
    if not name or name.group(1).split("::")[-1] in CONTROL:
        return None
    return name.group(1)


def long_functions(path, limit):
    text = strip(open(path, encoding="utf-8", errors="replace").read())
    line_of = lambda pos: text.count("\n", 0, pos) + 1
    stack = []  # (name or None, start line) per open brace
    found = []
    for m in re.finditer(r"[{}]", text):
        if m.group() == "{":
            inside_function = any(name for name, _ in stack)
            name = None if inside_function else function_name(text[max(0, m.start() - 600):m.start()])
            start = line_of(m.start())
            if name:
                # the signature may start lines earlier: find the line holding the name
                head = text[max(0, m.start() - 600):m.start()]
                start = line_of(m.start() - len(head) + head.rfind(name.split("::")[-1]))
            stack.append((name, start))
        elif stack:
            name, start = stack.pop()
            if name:
                lines = line_of(m.start()) - start + 1
                if lines > limit:
                    found.append((start, name, lines))
    return found


def main(argv):
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    source_dir, limit, folders = argv[1], int(argv[2]), argv[3:]
    problems = []
    for folder in folders:
        for root, _, names in os.walk(os.path.join(source_dir, folder)):
            for name in sorted(names):
                if name.endswith(SUFFIXES):
                    path = os.path.join(root, name)
                    for start, fn, lines in long_functions(path, limit):
                        problems.append(f"{os.path.relpath(path, source_dir)}:{start}: {fn} is "
                                        f"{lines} lines (limit {limit})")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
