#!/usr/bin/env python3
"""Writes the test images of tests/data/obj-textures (and the truncated map of the bad corpus)
from the texel table below, with zlib alone (no lambert code): 8-bit RGB PNGs, filter 0.

texels.png: 4x3 texels, asymmetric both ways (no row or column equals another, no mirror image of
the table equals it), so that a flipped or shifted lookup shows. tests/test_obj_textures.cpp holds
the same table. 'tex els.png' is the same image under a name with a space.
"""
import struct
import zlib
from pathlib import Path

TEXELS = [
    [(255, 10, 128), (40, 200, 90), (128, 128, 128), (230, 60, 20)],
    [(0, 90, 255), (180, 250, 5), (70, 30, 160), (255, 255, 255)],
    [(100, 0, 60), (20, 140, 220), (210, 170, 40), (60, 60, 250)],
]


def png(rows):
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


here = Path(__file__).resolve().parent
data = png(TEXELS)
(here / "texels.png").write_bytes(data)
(here / "tex els.png").write_bytes(data)
(here.parent / "bad" / "obj" / "obj-map-truncated.png").write_bytes(data[: len(data) - 30])
