#!/usr/bin/env python3
"""png_stats.py: what a picture shows, with the standard library only.

    png_stats.py FILE.png

Decodes an 8-bit RGB or RGBA PNG (zlib + the five scanline filters) and
prints one line: "WIDTH HEIGHT INK YELLOW BLUE": the image size, the
fraction of pixels that are not white background, and the fractions that
are shaded versions of the renderer's activity colours (yellow: red and
green well above blue; blue: blue well above red). Exit status 1 with a
message for a file it cannot read.
"""
import struct
import sys
import zlib


def fail(msg):
    print("png_stats: " + msg, file=sys.stderr)
    sys.exit(1)


def decode(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("%s is not a PNG" % path)
    pos, idat, w = 8, b"", None
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                fail("%s: only 8-bit RGB/RGBA, non-interlaced" % path)
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    if w is None:
        fail("%s: no IHDR" % path)
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, bpp, rows


def main():
    if len(sys.argv) != 2:
        fail("usage: png_stats.py FILE.png")
    w, h, bpp, rows = decode(sys.argv[1])
    ink = yellow = blue = 0
    for line in rows:
        for x in range(w):
            r, g, b = line[bpp * x], line[bpp * x + 1], line[bpp * x + 2]
            if r > 245 and g > 245 and b > 245:
                continue
            ink += 1
            if r > b + 60 and g > b + 40:
                yellow += 1
            elif b > r + 60:
                blue += 1
    n = float(w * h)
    print("%d %d %.4f %.4f %.4f" % (w, h, ink / n, yellow / n, blue / n))


if __name__ == "__main__":
    main()
