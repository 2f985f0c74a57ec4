#!/usr/bin/env python3
"""Fails when a test skipped that may not skip: every skip must be in tests/allowed-skips.txt.

usage: check_skips.py ALLOWED RESULTS

ALLOWED is tests/allowed-skips.txt: one allowed skip a line, three fields separated by " | ":
the ctest name (an fnmatch pattern), a text the skip message must contain, and why this skip is
allowed; `#` starts a comment line. RESULTS is the JUnit file of `ctest --output-junit`
(tools/dqanim test writes it). A skip is allowed only when its name matches an entry and its
output contains that entry's text, so a test that skips for another reason than the one it may
skip for fails the check too. Prints each skip that is not allowed with the last lines of its
output and exits 1 when there is any; prints the allowed ones that happened on one line each.
"""
import fnmatch
import sys
import xml.etree.ElementTree as ET


def read_allowed(path):
    """The entries of ALLOWED as (pattern, message, why); exits 2 on a malformed line."""
    entries = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            fields = [field.strip() for field in line.split(" | ")]
            if len(fields) != 3 or not all(fields):
                sys.exit(f"{path}:{number}: expected 'NAME | SKIP MESSAGE | WHY', got: {line}")
            entries.append(tuple(fields))
    return entries


def skipped_tests(path):
    """The skipped tests of RESULTS as (name, output)."""
    skips = []
    for case in ET.parse(path).getroot().iter("testcase"):
        skipped = case.find("skipped")
        if skipped is None and case.get("status") not in ("notrun", "disabled"):
            continue
        output = case.findtext("system-out") or ""
        if skipped is not None:
            output = (skipped.get("message") or "") + "\n" + output
        skips.append((case.get("name"), output))
    return skips


def skip_message(output):
    """gtest's skip message (the lines after "file:line: Skipped"), else the output's last lines."""
    lines = output.strip().splitlines()
    for i, line in enumerate(lines):
        if line.endswith(": Skipped"):
            end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("[")), len(lines))
            return lines[i + 1:end]
    return lines[-6:]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.strip().splitlines()[2])
    allowed = read_allowed(sys.argv[1])
    forbidden = 0
    for name, output in skipped_tests(sys.argv[2]):
        why = next((why for pattern, message, why in allowed
                    if fnmatch.fnmatchcase(name, pattern) and message in output), None)
        if why is not None:
            print(f"allowed skip: {name} ({why})")
            continue
        forbidden += 1
        message = "\n".join("    " + line for line in skip_message(output))
        print(f"SKIPPED BUT MAY NOT: {name} (not in {sys.argv[1]} with this message)\n{message}")
    if forbidden:
        print(f"{forbidden} test(s) skipped that must run here: install what they name, or add "
              f"the skip to {sys.argv[1]} with its reason")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
