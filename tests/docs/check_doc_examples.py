#!/usr/bin/env python3
"""Every scene example in the README and docs/ runs as written.

usage: check_doc_examples.py DQANIM SOURCE_DIR

Reads the fenced ```json and ```jsonc blocks of README.md and docs/*.md. A block with "bodies" is
a whole scene and must pass `dqanim poses FILE --frames 0` (parsing and building the motion); a
block that is an object with "type" is a motion, one with "primitive" a mesh: each is put into a
one-body scene and run the same way (a motion's relative "file", a trajectory's, is taken relative
to scenes/, as the example scenes write it: "../assets/…"). Other JSON blocks (factor input, output samples) are not
scenes and are skipped. Prints "FILE:LINE: exit N: MESSAGE" for each example that fails and exits
1 when there is any; prints how many examples ran.
"""
import json
import os
import re
import subprocess
import sys
import tempfile


def fenced_blocks(path):
    """(first line number, language, text) of each fenced block of the Markdown file."""
    blocks, language, start, lines = [], None, 0, []
    for number, line in enumerate(open(path, encoding="utf-8"), 1):
        fence = re.match(r"^```(\w*)\s*$", line)
        if fence and language is None:
            language, start, lines = fence.group(1), number + 1, []
        elif fence:
            blocks.append((start, language, "".join(lines)))
            language = None
        elif language is not None:
            lines.append(line)
    return blocks


def strip_comments(text):
    """The text without // line comments (outside strings) and /* */ comments: for json.loads."""
    out, i, in_string = [], 0, False
    while i < len(text):
        c = text[i]
        if in_string:
            out.append(c)
            if c == "\\":
                out.append(text[i + 1])
                i += 1
            elif c == '"':
                in_string = False
        elif c == '"':
            in_string = True
            out.append(c)
        elif text.startswith("//", i):
            while i < len(text) and text[i] != "\n":
                i += 1
            continue
        elif text.startswith("/*", i):
            i = text.index("*/", i) + 2
            continue
        else:
            out.append(c)
        i += 1
    return "".join(out)


def as_scene(text, source):
    """The example as a scene text to run, or None when it is no scene, motion or mesh."""
    try:
        value = json.loads(strip_comments(text))
    except ValueError:
        return None
    if not isinstance(value, dict):
        return None
    if "bodies" in value:
        return text  # as written, comments and all
    if "type" in value:
        if isinstance(value.get("file"), str) and not os.path.isabs(value["file"]):
            value["file"] = os.path.normpath(os.path.join(source, "scenes", value["file"]))
        return json.dumps({"bodies": [{"name": "b", "mesh": {"primitive": "cube"},
                                       "motion": value}]})
    if "primitive" in value:
        return json.dumps({"bodies": [{"name": "b", "mesh": value}]})
    return None


def main():
    dqanim, source = sys.argv[1], sys.argv[2]
    files = ["README.md"] + sorted("docs/" + f for f in os.listdir(os.path.join(source, "docs"))
                                   if f.endswith(".md"))
    ran, failures = 0, []
    with tempfile.TemporaryDirectory() as scratch:
        for name in files:
            for line, language, text in fenced_blocks(os.path.join(source, name)):
                if language not in ("json", "jsonc"):
                    continue
                scene = as_scene(text, source)
                if scene is None:
                    continue
                ran += 1
                path = os.path.join(scratch, "example.json")
                with open(path, "w", encoding="utf-8") as f:
                    f.write(scene)
                r = subprocess.run([dqanim, "poses", path, "--frames", "0"], capture_output=True,
                                   text=True, cwd=source)
                if r.returncode != 0:
                    failures.append(f"{name}:{line}: exit {r.returncode}: {r.stderr.strip()}")
    for failure in failures:
        print(failure)
    print(f"{ran} examples run, {len(failures)} failed")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
