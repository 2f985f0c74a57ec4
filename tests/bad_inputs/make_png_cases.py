#!/usr/bin/env python3
"""Writes the PNG files of tests/bad_inputs/diff/ and the PNG seeds of tests/fuzz/seeds/png/.

The files are committed; this script documents how each was made and regenerates them
byte for byte (standard library only: struct, zlib). Run from anywhere:
    python3 tests/bad_inputs/make_png_cases.py
"""
import pathlib
import struct
import zlib

HERE = pathlib.Path(__file__).resolve().parent / "diff"
SEEDS = HERE.parent.parent / "fuzz" / "seeds" / "png"
SIGNATURE = b"\x89PNG\r\n\x1a\n"


def chunk(kind: bytes, data: bytes, crc=None) -> bytes:
    if crc is None:
        crc = zlib.crc32(kind + data) & 0xFFFFFFFF
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def ihdr(width, height, depth=8, color=2, interlace=0) -> bytes:
    return chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, depth, color, 0, 0, interlace))


def raw_rows(width, height, samples, depth, value):
    row_bytes = (width * samples * depth + 7) // 8
    out = bytearray()
    for y in range(height):
        out.append(0)  # filter type None
        out.extend(((value(x, y)) & 0xFF) for x in range(row_bytes))
    return bytes(out)


def png(width, height, depth=8, color=2, extra=b"", value=lambda x, y: x * 7 + y * 13,
        interlace=0, samples=None) -> bytes:
    samples = samples or {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[color]
    if interlace:
        # Adam7: seven passes, each its own filtered sub-image.
        passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4),
                  (1, 0, 2, 2), (0, 1, 1, 2)]
        raw = bytearray()
        for x0, y0, dx, dy in passes:
            w = (width - x0 + dx - 1) // dx if width > x0 else 0
            h = (height - y0 + dy - 1) // dy if height > y0 else 0
            if w and h:
                raw.extend(raw_rows(w, h, samples, depth, value))
        raw = bytes(raw)
    else:
        raw = raw_rows(width, height, samples, depth, value)
    return (SIGNATURE + ihdr(width, height, depth, color, interlace) + extra +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def write(path: pathlib.Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)


def main() -> None:
    reference = png(16, 12)
    write(HERE / "good" / "reference.png", reference)
    write(HERE / "good" / "different.png", png(16, 12, value=lambda x, y: x * 7 + y * 13 + 40))

    cases = {}
    cases["empty"] = b""
    cases["not_png"] = b"This is a text file that happens to end in .png\n"
    cases["jpeg_signature"] = b"\xff\xd8\xff\xe0\x00\x10JFIF\x00" + bytes(40)
    cases["signature_only"] = SIGNATURE
    cases["truncated_in_header"] = reference[:20]
    idat_at = reference.index(b"IDAT")
    cases["truncated_in_image_data"] = reference[:idat_at + 20]
    cases["truncated_before_end"] = reference[:-12]
    cases["truncated_in_end_crc"] = reference[:-2]
    # A damaged CRC (the data intact) in the header and in the image data chunk.
    corrupt = bytearray(reference)
    corrupt[8 + 8 + 13 + 3] ^= 0x55  # the last byte of IHDR's CRC
    cases["bad_crc_in_header"] = bytes(corrupt)
    idat_length = int.from_bytes(reference[idat_at - 4:idat_at], "big")
    corrupt = bytearray(reference)
    corrupt[idat_at + 4 + idat_length] ^= 0x55  # the first byte of IDAT's CRC
    cases["bad_crc_in_image_data"] = bytes(corrupt)
    # A damaged byte inside the image data (its CRC no longer matches either).
    corrupt = bytearray(reference)
    corrupt[idat_at + 10] ^= 0x55
    cases["damaged_image_data"] = bytes(corrupt)
    # Damaged deflate data under a correct CRC.
    raw = raw_rows(16, 12, 3, 8, lambda x, y: x)
    bad_stream = bytearray(zlib.compress(raw, 9))
    bad_stream[2:8] = b"\xff\xff\xff\xff\xff\xff"
    cases["bad_zlib_stream"] = (SIGNATURE + ihdr(16, 12) + chunk(b"IDAT", bytes(bad_stream)) +
                                chunk(b"IEND", b""))
    adler = bytearray(zlib.compress(raw, 9))
    adler[-1] ^= 0xFF
    cases["bad_zlib_checksum"] = (SIGNATURE + ihdr(16, 12) + chunk(b"IDAT", bytes(adler)) +
                                  chunk(b"IEND", b""))
    # Too little image data for the header's size.
    cases["image_data_too_short"] = (SIGNATURE + ihdr(16, 12) +
                                     chunk(b"IDAT", zlib.compress(raw[:50], 9)) +
                                     chunk(b"IEND", b""))
    cases["no_image_data"] = SIGNATURE + ihdr(16, 12) + chunk(b"IEND", b"")
    # Absurd sizes: refused from the header, before any pixel buffer is allocated.
    tiny = zlib.compress(b"\x00" * 64, 9)
    cases["width_zero"] = SIGNATURE + ihdr(0, 12) + chunk(b"IDAT", tiny) + chunk(b"IEND", b"")
    cases["height_zero"] = SIGNATURE + ihdr(16, 0) + chunk(b"IDAT", tiny) + chunk(b"IEND", b"")
    cases["side_too_large"] = (SIGNATURE + ihdr(100000, 4) + chunk(b"IDAT", tiny) +
                               chunk(b"IEND", b""))
    cases["width_negative_as_signed"] = (SIGNATURE + ihdr(0xFFFFFFF0, 4) + chunk(b"IDAT", tiny) +
                                         chunk(b"IEND", b""))
    cases["too_many_pixels"] = (SIGNATURE + ihdr(30000, 30000) + chunk(b"IDAT", tiny) +
                                chunk(b"IEND", b""))
    cases["more_pixels_than_the_file_holds"] = (SIGNATURE + ihdr(10000, 10000) +
                                                chunk(b"IDAT", tiny) + chunk(b"IEND", b""))
    cases["bad_bit_depth"] = SIGNATURE + ihdr(16, 12, depth=3) + chunk(b"IDAT", tiny) + \
        chunk(b"IEND", b"")
    cases["bad_color_type"] = SIGNATURE + ihdr(16, 12, color=5) + chunk(b"IDAT", tiny) + \
        chunk(b"IEND", b"")
    cases["palette_missing"] = png(16, 12, color=3, value=lambda x, y: 0)
    cases["first_chunk_not_header"] = SIGNATURE + chunk(b"IDAT", tiny) + chunk(b"IEND", b"")
    for name, data in cases.items():
        write(HERE / f"{name}.png", data)

    # Fuzzing seeds: valid files of every colour type and several bit depths, interlaced,
    # with palette and tRNS, plus a few of the broken ones above.
    plte = chunk(b"PLTE", bytes(range(48)))
    seeds = {
        "rgb8": png(8, 6),
        "rgba8": png(5, 4, color=6),
        "grey1": png(9, 3, depth=1, color=0),
        "grey4": png(7, 3, depth=4, color=0),
        "grey8": png(6, 5, color=0),
        "grey16": png(4, 4, depth=16, color=0),
        "grey_alpha8": png(4, 3, color=4),
        "rgb16": png(3, 3, depth=16),
        "rgba16": png(3, 2, depth=16, color=6),
        "palette2": png(6, 2, depth=2, color=3, extra=plte, value=lambda x, y: 0x1B),
        "palette8_trns": png(4, 4, color=3, extra=plte + chunk(b"tRNS", b"\x00\x80"),
                             value=lambda x, y: (x + y) % 16),
        "rgb8_trns": png(4, 4, extra=chunk(b"tRNS", b"\x00\x07\x00\x0d\x00\x00")),
        "rgb8_interlaced": png(9, 9, interlace=1),
        "text_chunk": png(4, 4, extra=chunk(b"tEXt", b"Comment\x00made for fuzzing") +
                          chunk(b"zTXt", b"Title\x00\x00" + zlib.compress(b"seed", 9))),
        "truncated": reference[:idat_at + 20],
    }
    for name, data in seeds.items():
        write(SEEDS / f"{name}.png", data)


if __name__ == "__main__":
    main()
