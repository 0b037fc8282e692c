#!/usr/bin/env python3
"""png_pixels.py: the colours of chosen pixels of a PNG (standard library).

    png_pixels.py FILE.png X Y [X Y ...]

Prints one line "R G B" (0-255) per pixel asked for, x to the right and
y down from the top left corner, as the renderer places them. Exit
status 1 with a message for a file it cannot read or a pixel outside.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_stats import decode, fail  # noqa: E402


def main():
    if len(sys.argv) < 4 or len(sys.argv) % 2:
        fail("usage: png_pixels.py FILE.png X Y [X Y ...]")
    w, h, bpp, rows = decode(sys.argv[1])
    for i in range(2, len(sys.argv), 2):
        x, y = int(sys.argv[i]), int(sys.argv[i + 1])
        if not (0 <= x < w and 0 <= y < h):
            fail("pixel %d %d outside %d x %d" % (x, y, w, h))
        line = rows[y]
        print(line[bpp * x], line[bpp * x + 1], line[bpp * x + 2])


if __name__ == "__main__":
    main()
