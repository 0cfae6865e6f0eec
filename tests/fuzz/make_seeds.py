#!/usr/bin/env python3
"""Writes the fuzzer's raw-outline seeds (tests/fuzz/seeds/*.gsol): "GSOL", a knob byte, then
contours of (count byte, count × (control, end) int16 pairs in 1/1024 em), as fuzz_font.cpp
reads them. The font seeds are fonts/ and tests/bad_input/ (see run.sh)."""
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds")


def seed(name, knob, contours):
    data = b"GSOL" + bytes([knob])
    for c in contours:
        data += bytes([len(c) - 1])
        for (cx, cy), (ex, ey) in c:
            data += struct.pack("<hhhh", cx, cy, ex, ey)
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def main():
    os.makedirs(HERE, exist_ok=True)
    # The first pair is (start point, first end point); later pairs are (control, end).
    seed("square.gsol", 0, [[((0, 0), (700, 0)), ((700, 0), (700, 700)), ((700, 700), (0, 700))]])
    seed("curves.gsol", 0x5A, [[((100, 0), (600, 0)), ((900, 350), (600, 700)), ((-200, 350), (100, 0))]])
    # A 1-degree spike and a hair-thin stem.
    seed("spike.gsol", 0x21, [[((0, 0), (1000, 9)), ((1000, 9), (0, 18))], [((200, 100), (202, 100)),
                                                                            ((202, 100), (202, 900)),
                                                                            ((202, 900), (200, 900))]])
    # Overlapping contours with coincident and collinear points.
    seed("overlap.gsol", 0xC3, [[((0, 0), (500, 0)), ((500, 0), (500, 0)), ((500, 500), (0, 500))],
                               [((250, 250), (750, 250)), ((750, 250), (750, 750)), ((500, 750), (250, 750))]])
    # Tangents on texel-centre rows and a control point on the joint.
    seed("tangent.gsol", 0x7F, [[((0, 32), (512, 32)), ((512, 32), (512, 544)), ((0, 544), (0, 544))]])


if __name__ == "__main__":
    main()
