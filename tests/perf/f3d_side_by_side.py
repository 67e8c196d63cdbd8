#!/usr/bin/env python3
"""A model rendered by lambert and by f3d, side by side (docs/models.md#duck-against-f3d).

    python3 tests/perf/f3d_side_by_side.py build/lambert MODEL.glb OUT.png [--size 480x320]

Renders MODEL with `lambert render` twice (linear output as by default, and `--srgb`) and with
`f3d --output` under Xvfb (`xvfb-run`), all at the same size from each program's default camera
(both fit the model and look at glTF's front), and writes the three images in one row to OUT.png.
It then prints, for each image, the mean colour of the pixels that are not background and the
share of them that are "yellow" (R and G both above 1.4 x B) and "orange" (R above 1.6 x G):
the colours a reader of the Duck's reference screenshot would name. Measurement only: f3d is not a
dependency of lambert and this script is not part of the test suite. Standard library only.
"""
import argparse
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib


def read_png(path):
    """8-bit RGB or RGBA, non-interlaced PNG -> (width, height, rows of RGB tuples)."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(f'{path}: not a PNG')
    pos, idat, ihdr = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            ihdr = struct.unpack('>IIBBBBB', body)
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    w, h, depth, ctype, _, _, interlace = ihdr
    if depth != 8 or ctype not in (2, 6) or interlace:
        raise ValueError(f'{path}: only 8-bit RGB/RGBA non-interlaced PNGs are read here')
    bpp = 3 if ctype == 2 else 4
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x * bpp:x * bpp + 3]) for x in range(w)])
        prev = line
    return w, h, rows


def write_png(path, w, h, rows):
    raw = b''.join(b'\x00' + bytes(c for px in row for c in px) for row in rows)

    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack('>I', zlib.crc32(kind + body))

    with open(path, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) +
                chunk(b'IDAT', zlib.compress(raw, 9)) + chunk(b'IEND', b''))


def summary(rows):
    """Mean colour and yellow / orange shares of the pixels that differ from the corner pixel."""
    bg = rows[0][0]
    fg = [p for row in rows for p in row if max(abs(p[i] - bg[i]) for i in range(3)) > 12]
    if not fg:
        return 0, (0, 0, 0), 0.0, 0.0
    mean = tuple(sum(p[i] for p in fg) / len(fg) for i in range(3))
    yellow = sum(1 for r, g, b in fg if r > 1.4 * b + 8 and g > 1.4 * b + 8 and r <= 1.6 * g) / len(fg)
    orange = sum(1 for r, g, b in fg if r > 1.6 * g + 8) / len(fg)
    return len(fg), mean, yellow, orange


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('lambert')
    ap.add_argument('model')
    ap.add_argument('out')
    ap.add_argument('--size', default='480x320')
    a = ap.parse_args()
    w, h = (int(v) for v in a.size.split('x'))
    if not shutil.which('f3d') or not shutil.which('xvfb-run'):
        sys.exit('f3d and xvfb-run are needed (apt install f3d xvfb); they are not lambert dependencies')
    tmp = tempfile.mkdtemp(prefix='side-by-side-')
    shots = [('lambert (linear)', [a.lambert, 'render', a.model, '-o', f'{tmp}/lin.png', '--size', a.size], 'lin'),
             ('lambert --srgb', [a.lambert, 'render', a.model, '-o', f'{tmp}/srgb.png', '--size', a.size, '--srgb'], 'srgb'),
             ('f3d 1.3 (Xvfb)', ['xvfb-run', '-a', '-s', '-screen 0 1280x1024x24', 'f3d', f'--output={tmp}/f3d.png',
                                 f'--resolution={w},{h}', a.model], 'f3d')]
    images = []
    for label, cmd, name in shots:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=120)
        iw, ih, rows = read_png(f'{tmp}/{name}.png')
        if (iw, ih) != (w, h):
            sys.exit(f'{label}: {iw}x{ih}, not {w}x{h}')
        n, mean, yellow, orange = summary(rows)
        print(f'{label:18} model pixels {n:6d}  mean RGB ({mean[0]:5.1f}, {mean[1]:5.1f}, {mean[2]:5.1f})  '
              f'yellow {100 * yellow:4.1f} %  orange {100 * orange:4.1f} %')
        images.append(rows)
    gap = 4
    out = []
    for y in range(h):
        row = []
        for i, img in enumerate(images):
            if i:
                row += [(255, 255, 255)] * gap
            row += img[y]
        out.append(row)
    write_png(a.out, len(images) * w + (len(images) - 1) * gap, h, out)
    shutil.rmtree(tmp)
    print(f'wrote {a.out}')


if __name__ == '__main__':
    main()
