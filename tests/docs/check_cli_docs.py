#!/usr/bin/env python3
"""Every option of every `dqanim` subcommand's --help is in docs/cli.md, and the reverse.

An option counts as documented under its long name (`--output` for `-o,--output`), a short-only
option under its short one.

usage: check_cli_docs.py DQANIM docs/cli.md

docs/cli.md has one section per subcommand, headed "## `dqanim CMD ...`"; the options of CMD are
the words "-x" and "--long" in that section. The subcommands are those `dqanim --help` lists
under "Subcommands:" (and theirs, "golden check"), so that a new one cannot go unchecked; the
options of each are those its `dqanim CMD --help` lists under "Options:" (CLI11's format:
"  -o,--output TEXT  ..."). Prints
each option missing on one side as "CMD: --opt: in --help, not in docs/cli.md" (or the reverse)
and exits 1 when there is any.
"""
import re
import subprocess
import sys

OPTION = re.compile(r"(?<![\w-])(--[a-z][a-z0-9-]*|-[a-zA-Z])(?![\w-])")


def help_text(dqanim, command):
    return subprocess.run([dqanim, *command.split(), "--help"], capture_output=True, text=True,
                          check=True).stdout


def commands(dqanim, parent=""):
    """Every leaf subcommand under `parent`, as "golden check", from the "Subcommands:" lists."""
    lines = help_text(dqanim, parent).splitlines()
    if "Subcommands:" not in (line.strip() for line in lines):
        return [parent] if parent else []
    found, inside = [], False
    for line in lines:
        if line.strip() == "Subcommands:":
            inside = True
        elif inside and re.match(r"^  [a-z]", line):
            found += commands(dqanim, f"{parent} {line.split()[0]}".strip())
        elif inside and line.strip():
            inside = False
    return found


def help_options(dqanim, command):
    """The options --help lists, each as the set of its names ({"-o", "--output"})."""
    text = help_text(dqanim, command)
    options, inside = [], False
    for line in text.splitlines():
        if line.strip() in ("Options:", "OPTIONS:"):
            inside = True
            continue
        if inside and line and not line.startswith(" "):
            inside = False
        # An option line starts with two spaces and a dash; its first word holds the names.
        match = re.match(r"^  (-[^ ]+)", line) if inside else None
        if match:
            options.append({n for n in match.group(1).split(",") if n.startswith("-")})
    return [names for names in options if not names & {"-h", "--help"}]


def doc_sections(path):
    sections, current = {}, None
    for line in open(path, encoding="utf-8"):
        heading = re.match(r"^## `dqanim (\w+(?: [a-z]+)?)", line)
        if heading:
            current = heading.group(1)
            sections[current] = line  # the heading's synopsis names options too
            continue
        if line.startswith("## "):
            current = None
        if current:
            sections[current] += line
    return sections


def doc_options(section_text):
    # Inline code and the heading only: prose dashes ("a - b") are not options.
    code = " ".join(re.findall(r"`([^`]*)`", section_text))
    return set(OPTION.findall(code))


def main():
    dqanim, cli_md = sys.argv[1], sys.argv[2]
    sections = doc_sections(cli_md)
    problems = []
    for command in commands(dqanim):
        if command not in sections:
            problems.append(f"{command}: no section \"## `dqanim {command} ...`\" in {cli_md}")
            continue
        in_help = help_options(dqanim, command)
        in_docs = doc_options(sections[command]) - {"-h", "--help"}
        # An option is documented under its long name (--output for -o,--output: a reader looks
        # up the name a script spells out); a short-only option under its short one.
        for names in in_help:
            wanted = {n for n in names if n.startswith("--")} or names
            for name in sorted(wanted - in_docs):
                problems.append(f"{command}: {name}: in --help, not in {cli_md}")
        known = set().union(*in_help) if in_help else set()
        for option in sorted(in_docs - known):
            problems.append(f"{command}: {option}: in {cli_md}, not in --help")
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
