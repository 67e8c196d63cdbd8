#!/usr/bin/env python3
"""Writes quads.png, the reference image of quads.json at 64x64, from the lecture's formula alone.

Nothing of lambert runs here: the pixels come from the scene's numbers and the formula
    c = color * ambient + color * diffuse * max(dot(L, N), 0)
in double precision, stored as round(255 * clamp(c, 0, 1)) (what an 8-bit target holds), and the
PNG is written with Python's zlib (filter 0 on every row), not with lambert's encoder.

The geometry is chosen so that no rasterization rule is involved: the camera at (0, 0, 4) looks
down -Z with a 90-degree field of view, so the plane z = 0 maps 1/8 world unit to one pixel of a
64x64 image, and every quad edge falls on a pixel boundary (the quads span world x, y in
[0.5, 2] and [-2, -0.5], pixels [36, 48) and [16, 28)). Each pixel centre lies half a pixel
inside or outside every edge.

    python3 tests/data/reference/make_quads.py    # rewrites quads.png beside this script
"""
import math
import struct
import zlib
from pathlib import Path

SIZE = 64
AMBIENT = 0.3
LIGHT_TOWARDS = (0.2, 0.3, 1.0)
LIGHT_DIFFUSE = (1.2, 1.1, 1.0)
BACKGROUND = (0.2, 0.4, 0.6)
# (centre x, centre y, colour): quads of half-size 0.75 facing +Z (the scene's rotated planes)
QUADS = [(-1.25, 1.25, (0.9, 0.5, 0.2)), (1.25, 1.25, (0.2, 0.8, 0.4)),
         (-1.25, -1.25, (0.6, 0.6, 0.9)), (1.25, -1.25, (0.1, 0.3, 0.7))]
HALF = 0.75
EYE_Z = 4.0


def unorm8(v):
    return int(math.floor(min(max(v, 0.0), 1.0) * 255.0 + 0.5))


def shade(colour):
    n = (0.0, 0.0, 1.0)
    length = math.sqrt(sum(t * t for t in LIGHT_TOWARDS))
    n_dot_l = max(sum(a * b / length for a, b in zip(n, LIGHT_TOWARDS)), 0.0)
    return [c * AMBIENT + c * d * n_dot_l for c, d in zip(colour, LIGHT_DIFFUSE)]


def pixel(px, py):
    # The ray through the pixel centre meets z = 0 at world (x, y): fov 90 means tan(45) = 1.
    ndc_x = (px + 0.5) / SIZE * 2.0 - 1.0
    ndc_y = 1.0 - (py + 0.5) / SIZE * 2.0
    x, y = ndc_x * EYE_Z, ndc_y * EYE_Z
    for cx, cy, colour in QUADS:
        if abs(x - cx) < HALF and abs(y - cy) < HALF:
            return [unorm8(v) for v in shade(colour)]
    return [unorm8(v) for v in BACKGROUND]


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def main():
    rows = b"".join(b"\0" + bytes(v for px in range(SIZE) for v in pixel(px, py)) for py in range(SIZE))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 2, 0, 0, 0)) +
           chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))
    (Path(__file__).resolve().parent / "quads.png").write_bytes(png)


if __name__ == "__main__":
    main()
