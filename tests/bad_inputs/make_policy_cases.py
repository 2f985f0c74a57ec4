#!/usr/bin/env python3
"""Makes the inputs of tests/bad_inputs/policy/ that are too large to commit: make_policy_cases.py
KIND DIR writes DIR/<file> for one case (README.md, "setup" lines).

Kinds:
  ghosts       DIR/ghosts.json: 10,000 bodies with 1,000 ghosts each (10,010,000 draws a frame)
  bodies       DIR/bodies.json: 10,000 bodies, 2 frames (for `strobe -n 1000`)
  poses        DIR/poses.json: 10,000 bodies, 1,000,000 frames (10^10 poses)
  trails       DIR/trails.json: 10,000 bodies with a trail each (6,020,000 trail points a frame)
  rgba_pair    DIR/a.png, DIR/b.png: 16384 × 16384 RGBA, all zero, about 1 MB each
  grey_pair    DIR/a.png, DIR/b.png: 32768 × 8192 grey, all zero, about 260 KB each
  nested       DIR/policy.json: {"limits": [[[…]]]} nested 10^5 deep (crashed every command: the
               message formatted the value recursively)
"""
import json
import os
import struct
import sys
import zlib


def scene(bodies, frames=1, **body):
    return {"output": {"width": 64, "height": 48, "frames": frames},
            "bodies": [dict({"name": "b%d" % i, "mesh": {"primitive": "cube"}}, **body)
                       for i in range(bodies)]}


def chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data +
            struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def zero_png(width, height, colour_type, channels):
    """A PNG of zeros, compressed row by row (never the whole image in memory)."""
    compressor = zlib.compressobj(9)
    row = bytes(1 + width * channels)  # filter byte 0, then the pixels
    parts = [compressor.compress(row) for _ in range(height)]
    parts.append(compressor.flush())
    ihdr = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", b"".join(parts)) +
            chunk(b"IEND", b""))


def main():
    kind, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    scenes = {"ghosts": lambda: scene(10000, ghosts=1000),
              "bodies": lambda: scene(10000, frames=2),
              "poses": lambda: scene(10000, frames=1000000),
              "trails": lambda: scene(10000, trail=True)}
    if kind in scenes:
        with open(os.path.join(out, kind + ".json"), "w") as f:
            json.dump(scenes[kind](), f)
    elif kind == "nested":
        with open(os.path.join(out, "policy.json"), "w") as f:
            f.write('{"limits": ' + "[" * 100000 + "]" * 100000 + "}")
    elif kind in ("rgba_pair", "grey_pair"):
        png = zero_png(16384, 16384, 6, 4) if kind == "rgba_pair" else zero_png(32768, 8192, 0, 1)
        for name in ("a.png", "b.png"):
            with open(os.path.join(out, name), "wb") as f:
                f.write(png)
    else:
        sys.exit("unknown kind " + kind)


if __name__ == "__main__":
    main()
