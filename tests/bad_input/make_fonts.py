#!/usr/bin/env python3
"""Writes the small hand-made fonts of tests/bad_input/ (and the fuzzer's tiny seeds).

Each is a minimal TrueType file (head, hhea, maxp, cmap format 4, hmtx, loca, glyf) built
with struct, so the bytes are exactly what the tests say they are:
  tiny.ttf         valid: 'A' (triangle with a hole), 'o' (all off-curve points), 'I' (box)
  degenerate.ttf   'A': a box plus a 1-point, a 2-point (hairline), a collinear and a
                   repeated-point contour; 'B': only degenerate contours; 'C': no contours
  huge.ttf         unitsPerEm 16: 'A' spans ±16000 units = ±1000 em; 'B' is a 1-em box
  many-curves.ttf  unitsPerEm 16384: 'A' is a comb of 15,000 teeth, 30,000 line segments each
                   spanning the glyph's height, so every horizontal band lists all of them (past
                   Slug's 16-bit band offsets at 16 bands); 30,001 points, within FreeType 2.12's
                   32,767 a glyph (FT_Outline.n_points is a short; the TrueType format allows
                   65,535); 'B' a 0.8-em box
  tall.ttf         unitsPerEm 256: 'I' is 0.1 em wide and 120 em tall (within the ±64 em limit;
                   its field at 140 texels per em is taller than a 16384-texel texture)
  bitmap-only.bdf  a BDF bitmap font (no outlines)
Run from anywhere: python3 tests/bad_input/make_fonts.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def glyf_simple(contours):
    """contours: list of lists of (x, y, on_curve). Returns the glyf record bytes."""
    if not contours:
        return b""
    pts = [p for c in contours for p in c]
    xs = [p[0] for p in pts]
    ys = [p[1] for p in pts]
    out = struct.pack(">hhhhh", len(contours), min(xs), min(ys), max(xs), max(ys))
    end = -1
    for c in contours:
        end += len(c)
        out += struct.pack(">H", end)
    out += struct.pack(">H", 0)  # no instructions
    out += bytes(1 if p[2] else 0 for p in pts)  # flags: on-curve bit, int16 deltas
    px = py = 0
    xb = yb = b""
    for x, y, _ in pts:
        xb += struct.pack(">h", x - px)
        yb += struct.pack(">h", y - py)
        px, py = x, y
    out += xb + yb
    while len(out) % 4:
        out += b"\0"
    return out


def cmap_format4(mapping):
    """mapping: {codepoint: glyph}; one segment per code point plus the final 0xFFFF."""
    cps = sorted(mapping)
    segs = [(c, c, (mapping[c] - c) & 0xFFFF) for c in cps] + [(0xFFFF, 0xFFFF, 1)]
    n = len(segs)
    sr = 2 * (1 << int(math.log2(n)))
    body = struct.pack(">HHHH", n * 2, sr, int(math.log2(n)), 2 * n - sr)
    body += b"".join(struct.pack(">H", s[1]) for s in segs) + struct.pack(">H", 0)
    body += b"".join(struct.pack(">H", s[0]) for s in segs)
    body += b"".join(struct.pack(">H", s[2]) for s in segs)
    body += b"".join(struct.pack(">H", 0) for s in segs)
    sub = struct.pack(">HHH", 4, 6 + len(body), 0) + body
    return struct.pack(">HH", 0, 1) + struct.pack(">HHI", 3, 1, 12) + sub


def ttf(glyphs, mapping, units_per_em=1000, ascender=800, descender=-200):
    """glyphs: list of (advance, contours); glyph 0 is .notdef."""
    records = [glyf_simple(c) for _, c in glyphs]
    loca = [0]
    for r in records:
        loca.append(loca[-1] + len(r))
    glyf = b"".join(records)
    allpts = [p for _, cs in glyphs for c in cs for p in c] or [(0, 0, 1)]
    xmin = min(p[0] for p in allpts)
    ymin = min(p[1] for p in allpts)
    xmax = max(p[0] for p in allpts)
    ymax = max(p[1] for p in allpts)
    n = len(glyphs)
    maxpts = max([sum(len(c) for c in cs) for _, cs in glyphs] + [1])
    maxcont = max([len(cs) for _, cs in glyphs] + [1])
    tables = {
        b"head": struct.pack(">IIIIHHqqhhhhHHhhh", 0x10000, 0x10000, 0, 0x5F0F3CF5, 0x000B, units_per_em, 0, 0,
                             xmin, ymin, xmax, ymax, 0, 8, 2, 1, 0),
        b"hhea": struct.pack(">Ihhh" + "H" + "hhh" + "hhh" + "hhhh" + "hH", 0x10000, ascender, descender, 0,
                             max(a for a, _ in glyphs), 0, 0, xmax, 1, 0, 0, 0, 0, 0, 0, 0, n),
        b"maxp": struct.pack(">IHHHHHHHHHHHHHH", 0x10000, n, maxpts, maxcont, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0),
        b"cmap": cmap_format4(mapping),
        b"hmtx": b"".join(struct.pack(">Hh", a, 0) for a, _ in glyphs),
        b"loca": b"".join(struct.pack(">I", o) for o in loca),
        b"glyf": glyf,
    }
    tags = sorted(tables)
    nt = len(tags)
    sr = 16 * (1 << int(math.log2(nt)))
    out = struct.pack(">IHHHH", 0x10000, nt, sr, int(math.log2(nt)), nt * 16 - sr)
    offset = 12 + 16 * nt
    data = b""
    for t in tags:
        body = tables[t]
        padded = body + b"\0" * (-len(body) % 4)
        checksum = sum(struct.unpack(">%dI" % (len(padded) // 4), padded)) & 0xFFFFFFFF
        out += struct.pack(">4sIII", t, checksum, offset + len(data), len(body))
        data += padded
    return out + data


def box(x0, y0, x1, y1):
    # Clockwise in y-up space, as TrueType outer contours are.
    return [(x0, y0, 1), (x0, y1, 1), (x1, y1, 1), (x1, y0, 1)]


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


def main():
    tri = [(50, 0, 1), (350, 700, 1), (650, 0, 1)]
    hole = [(250, 150, 1), (450, 150, 1), (350, 400, 1)]
    o = [(300, 0, 0), (50, 250, 0), (300, 500, 0), (550, 250, 0)]  # all off-curve: implied points
    write("tiny.ttf", ttf([(500, []), (700, [tri, hole]), (600, [o]), (300, [box(100, 0, 200, 700)])],
                          {ord("A"): 1, ord("o"): 2, ord("I"): 3}))

    point = [(500, 500, 1)]
    hair = [(100, 100, 1), (600, 600, 1)]
    collinear = [(100, 650, 1), (300, 650, 1), (600, 650, 1)]
    repeated = [(700, 0, 1), (700, 0, 1), (700, 300, 1), (700, 300, 0), (900, 300, 1), (900, 0, 1), (900, 0, 1)]
    write("degenerate.ttf",
          ttf([(500, []), (1000, [box(0, 0, 400, 400), point, hair, collinear, repeated]), (700, [point, hair]),
               (500, [])],
              {ord("A"): 1, ord("B"): 2, ord("C"): 3}))

    write("huge.ttf", ttf([(8, []), (8, [box(-16000, -16000, 16000, 16000)]), (16, [box(1, 0, 15, 14)])],
                          {ord("A"): 1, ord("B"): 2}, units_per_em=16, ascender=13, descender=-3))

    # Left to right along the teeth (one font unit apart, alternately at y = 0 and 12000), then
    # back along a base bar below them: clockwise, as TrueType outer contours are.
    comb = [(i, 0 if i % 2 == 0 else 12000, 1) for i in range(29999)]
    comb += [(29998, -400, 1), (0, -400, 1)]
    write("many-curves.ttf", ttf([(8192, []), (30000, [comb]), (16384, [box(1600, 0, 14400, 12800)])],
                                 {ord("A"): 1, ord("B"): 2}, units_per_em=16384, ascender=13107, descender=-3277))

    write("tall.ttf", ttf([(128, []), (64, [box(0, -15360, 26, 15360)])], {ord("I"): 1}, units_per_em=256,
                          ascender=230, descender=-26))

    with open(os.path.join(HERE, "bitmap-only.bdf"), "w") as f:
        f.write("STARTFONT 2.1\nFONT -gs-test-medium-r-normal--8-80-75-75-c-80-iso10646-1\nSIZE 8 75 75\n"
                "FONTBOUNDINGBOX 8 8 0 0\nSTARTPROPERTIES 2\nFONT_ASCENT 8\nFONT_DESCENT 0\nENDPROPERTIES\n"
                "CHARS 1\nSTARTCHAR A\nENCODING 65\nSWIDTH 500 0\nDWIDTH 8 0\nBBX 8 8 0 0\nBITMAP\n"
                "18\n24\n42\n42\n7E\n42\n42\n00\nENDCHAR\nENDFONT\n")


if __name__ == "__main__":
    main()
