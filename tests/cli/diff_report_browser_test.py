#!/usr/bin/env python3
"""`dqanim diff --report DIR` as a browser shows it: headless Chromium loads DIR/index.html.

usage: diff_report_browser_test.py DQANIM [--keep DIR]

Makes two folders of 160x120 frames (one identical, one with a small change, one whose colour
changed everywhere, one missing and one extra), runs `dqanim diff --report`, then Chromium
(Debian's `chromium`, headless) twice over:
  --dump-dom   the summary table's rows are worst first with their measures; every <img> was
               decoded (the page's script writes data-images, data-decoded and each image's
               data-natural-width after loading) and the comparison view's place on the page
               (data-rect);
  --screenshot at index.html?slider=0, ?slider=50 and ?slider=100: the comparison view of the
               worst frame shows the expected image's colour, the actual one's left of the cut
               and the expected one's right of it, and the actual image's colour.
Exits 77 (ctest's SKIP_RETURN_CODE) with a message when chromium is not installed. --keep DIR
keeps the frames, the report and the screenshots in DIR to look at.
"""
import html.parser
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

WIDTH, HEIGHT = 160, 120
EXPECTED_COLOUR = (40, 90, 200)  # the worst frame: blue in EXPECTED ...
ACTUAL_COLOUR = (230, 140, 30)  # ... orange in ACTUAL
SKIP = 77
WINDOW = "--window-size=1280,1800"
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


# --- PNG, with nothing but zlib -----------------------------------------------------------------

def encode_png(width, height, rows):
    """An 8-bit RGB PNG of `rows` (lists of (r, g, b))."""
    raw = b"".join(b"\0" + bytes(v for pixel in row for v in pixel) for row in rows)

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def decode_png(path):
    """(width, height, channels, rows of bytes) of an 8-bit RGB or RGBA PNG (Chromium's)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path + ": not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour in (2, 6), f"{path}: depth {depth}, colour type {colour}"
            channels = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows = zlib.decompress(idat), width * channels, []
    prior = bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind, line = raw[start], bytearray(raw[start + 1:start + 1 + stride])
        for i in range(stride):
            left = line[i - channels] if i >= channels else 0
            up, corner = prior[i], prior[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + left) & 255
            elif kind == 2:
                line[i] = (line[i] + up) & 255
            elif kind == 3:
                line[i] = (line[i] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                paeth = left if pa <= pb and pa <= pc else up if pb <= pc else corner
                line[i] = (line[i] + paeth) & 255
        rows.append(bytes(line))
        prior = line
    return width, height, channels, rows


def frame(colour, square=None, square_colour=(250, 250, 250)):
    """A WIDTH x HEIGHT frame of `colour` with an optional square (x0, y0, size)."""
    rows = []
    for y in range(HEIGHT):
        row = []
        for x in range(WIDTH):
            inside = square and square[0] <= x < square[0] + square[2] and \
                square[1] <= y < square[1] + square[2]
            row.append(square_colour if inside else colour)
        rows.append(row)
    return encode_png(WIDTH, HEIGHT, rows)


# --- the page as Chromium has it ----------------------------------------------------------------

class PageReader(html.parser.HTMLParser):
    """The summary rows (attributes and cell texts), the <img> attributes and <body>'s."""

    def __init__(self):
        super().__init__()
        self.rows, self.images, self.body, self.views = [], [], {}, []
        self._cell = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "body":
            self.body = attrs
        elif tag == "tr" and "data-rank" in attrs:
            self.rows.append({"attrs": attrs, "cells": []})
        elif tag == "td" and self.rows:
            self._cell = ""
        elif tag == "img":
            self.images.append(attrs)
        elif tag == "div" and "compare" in attrs.get("class", "").split():
            self.views.append(attrs)

    def handle_data(self, data):
        if self._cell is not None:
            self._cell += data

    def handle_endtag(self, tag):
        if tag == "td" and self._cell is not None:
            self.rows[-1]["cells"].append(self._cell.strip())
            self._cell = None


def chromium_run(chromium, profile, args, url):
    command = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
               "--hide-scrollbars", "--force-device-scale-factor=1",
               "--run-all-compositor-stages-before-draw",
               f"--user-data-dir={profile}", "--virtual-time-budget=3000", *args, url]
    run = subprocess.run(command, capture_output=True, text=True, timeout=90)
    if run.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {run.returncode}:\n{run.stderr[-2000:]}")
    return run.stdout


def region_colours(screenshot, x0, y0, x1, y1):
    """The set of RGB colours of the screenshot's pixels in [x0, x1) x [y0, y1)."""
    width, height, channels, rows = decode_png(screenshot)
    if not check(x1 <= width and y1 <= height,
                 f"{screenshot}: the comparison view ({x1}, {y1}) lies outside the "
                 f"{width}x{height} screenshot"):
        return set()
    return {tuple(rows[y][x * channels:x * channels + 3]) for y in range(y0, y1)
            for x in range(x0, x1)}


def near(colours, colour, tolerance=2):
    return bool(colours) and all(max(abs(a - b) for a, b in zip(c, colour)) <= tolerance
                                 for c in colours)


def run_test(dqanim, chromium, work):
    golden, out, report = (os.path.join(work, name) for name in ("golden", "out", "report"))
    os.makedirs(golden)
    os.makedirs(out)
    grey = (128, 128, 128)
    files = {  # name: (expected, actual); None: absent
        "f0_same.png": (frame(grey, (20, 20, 30)), frame(grey, (20, 20, 30))),
        "f1_moved.png": (frame(grey, (20, 20, 30)), frame(grey, (22, 20, 30))),
        "f2_colour.png": (frame(EXPECTED_COLOUR), frame(ACTUAL_COLOUR)),
        "f3_gone.png": (frame(grey), None),
        "f4_new.png": (None, frame(grey)),
    }
    for name, (expected, actual) in files.items():
        if expected:
            open(os.path.join(golden, name), "wb").write(expected)
        if actual:
            open(os.path.join(out, name), "wb").write(actual)

    run = subprocess.run([dqanim, "diff", golden, out, "--report", report, "--json"],
                         capture_output=True, text=True, timeout=60)
    check(run.returncode == 1, f"dqanim diff exited {run.returncode}, not 1: {run.stderr}")
    result = json.loads(run.stdout)
    index = os.path.join(report, "index.html")
    check(result.get("report") == index, f"JSON report is {result.get('report')!r}, not {index!r}")
    page_text = open(index, encoding="utf-8").read()
    check("http" not in page_text, "index.html names a network URL")

    profile = os.path.join(work, "chromium-profile")
    # The window of the screenshots below, so that the positions the page reports hold there.
    dom = chromium_run(chromium, profile, ["--dump-dom", WINDOW], "file://" + index + "?slider=0")
    open(os.path.join(work, "dom.html"), "w", encoding="utf-8").write(dom)
    page = PageReader()
    page.feed(dom)

    # Worst first: the missing and the extra file, then the colour change, the move, the same.
    order = [row["attrs"]["data-name"] for row in page.rows]
    check(order == ["f3_gone.png", "f4_new.png", "f2_colour.png", "f1_moved.png", "f0_same.png"],
          f"summary rows in the order {order}")
    results = [row["attrs"]["data-result"] for row in page.rows]
    check(results == ["missing", "extra", "different", "different", "pass"],
          f"summary results {results}")
    by_name = {row["attrs"]["data-name"]: row["cells"] for row in page.rows}
    # Cells: rank, frame, result, max delta, mean delta, over threshold, PSNR.
    worst = by_name.get("f2_colour.png", [])
    delta = max(abs(a - b) for a, b in zip(EXPECTED_COLOUR, ACTUAL_COLOUR))
    check(worst[3:6] == [str(delta), str(delta), f"{WIDTH * HEIGHT} (100%)"],
          f"f2_colour.png's measures {worst[3:6]}, expected max and mean delta {delta}, "
          f"{WIDTH * HEIGHT} (100%) over the threshold")
    moved = by_name.get("f1_moved.png", [])
    # The square's two edges moved by 2 columns: 4 columns of 30 pixels, white against grey.
    pixels = 4 * 30
    mean = pixels * (250 - 128) / (WIDTH * HEIGHT)
    over = f"{pixels} ({100 * pixels / (WIDTH * HEIGHT):.4g}%)"
    check(moved[3:6] == ["122", f"{mean:.4g}", over], f"f1_moved.png's measures {moved[3:6]}")
    same = by_name.get("f0_same.png", [])
    check(same[3:5] == ["0", "0"], f"f0_same.png's measures {same[3:6]}")

    # Every image decoded: 2 failing frames x (expected, actual, diff + the two of the slider).
    check(page.body.get("data-images") == "10" and page.body.get("data-decoded") == "10",
          f"images decoded: {page.body.get('data-decoded')} of {page.body.get('data-images')} "
          "(expected 10 of 10)")
    widths = sorted({image.get("data-natural-width") for image in page.images})
    check(widths == [str(WIDTH)], f"natural widths of the images {widths}")
    check(len(page.views) == 2 and page.views[0].get("data-slider") == "0",
          f"comparison views {page.views}")

    # The comparison view of the worst frame, where the page says it is.
    rect = [int(v) for v in page.views[0].get("data-rect", "0,0,0,0").split(",")] if page.views \
        else [0, 0, 0, 0]
    x, y, w, h = rect
    if not check(w >= WIDTH and h >= HEIGHT, f"comparison view at {rect}"):
        return
    top, bottom = y + h // 4, y + 3 * h // 4  # the middle band: clear of the corner labels
    left, middle, right = (x + 8, x + w // 2 - 8), (x + 8, x + w - 8), (x + w // 2 + 8, x + w - 8)
    # slider position: [(columns, the colour they must show)]
    wanted = {0: [(middle, EXPECTED_COLOUR)], 50: [(left, ACTUAL_COLOUR), (right, EXPECTED_COLOUR)],
              100: [(middle, ACTUAL_COLOUR)]}
    shown = {}
    for position, regions in wanted.items():
        shot = os.path.join(work, f"slider-{position}.png")
        # Headless Chromium now and then captures before every tile is painted: one retry.
        for attempt in range(2):
            chromium_run(chromium, profile, [f"--screenshot={shot}", WINDOW],
                         f"file://{index}?slider={position}")
            colours = [region_colours(shot, x0, top, x1, bottom) for (x0, x1), _ in regions]
            if all(near(c, colour) for c, (_, colour) in zip(colours, regions)):
                break
        shown[position] = colours
        for c, ((x0, x1), colour) in zip(colours, regions):
            check(near(c, colour), f"slider={position}: columns {x0}-{x1} show {sorted(c)[:4]}, "
                  f"not {colour} ({'EXPECTED' if colour == EXPECTED_COLOUR else 'ACTUAL'}'s)")
    check(shown[0] != shown[100], "the slider does not change what is shown")


def main():
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    dqanim, keep = args[0], None
    if len(args) == 3 and args[1] == "--keep":
        keep = args[2]
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if not chromium:
        print("SKIPPED: chromium is not installed (Debian package `chromium`, in "
              "tools/debian-packages.txt; `tools/dqanim` installs it)")
        return SKIP
    if keep:
        shutil.rmtree(keep, ignore_errors=True)
        os.makedirs(keep)
        run_test(dqanim, chromium, os.path.abspath(keep))
    else:
        with tempfile.TemporaryDirectory(prefix="dqanim-report-") as work:
            run_test(dqanim, chromium, work)
    for failure in failures:
        print("FAIL:", failure)
    if not failures:
        print("ok: the report's table, images and slider as Chromium shows them")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
