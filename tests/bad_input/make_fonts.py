#!/usr/bin/env python3
"""Writes the small hand-made fonts of tests/bad_input/ (and the fuzzer's tiny seeds).

Each is a minimal TrueType file (head, hhea, maxp, cmap format 4, hmtx, loca, glyf) built
with struct (the tables and the file through scripts/sfnt_writer.py), so the bytes are exactly
what the tests say they are:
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
import importlib.util
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def _load_sfnt_writer():
    # The TrueType pieces scripts/make-variable-font.py uses too, by path: tests/ is no package.
    path = os.path.join(HERE, "..", "..", "scripts", "sfnt_writer.py")
    spec = importlib.util.spec_from_file_location("sfnt_writer", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


sfnt_writer = _load_sfnt_writer()


def ttf(glyphs, mapping, units_per_em=1000, ascender=800, descender=-200):
    """glyphs: list of (advance, contours); glyph 0 is .notdef."""
    records = [sfnt_writer.glyf_simple(c) for _, c in glyphs]
    allpts = [p for _, cs in glyphs for c in cs for p in c] or [(0, 0, 1)]
    xmin, ymin, xmax, ymax = sfnt_writer.bounds(allpts)
    n = len(glyphs)
    maxpts = max([sum(len(c) for c in cs) for _, cs in glyphs] + [1])
    maxcont = max([len(cs) for _, cs in glyphs] + [1])
    return sfnt_writer.sfnt({
        b"head": sfnt_writer.head_table(units_per_em, xmin, ymin, xmax, ymax),
        b"hhea": sfnt_writer.hhea_table(ascender, descender, 0, max(a for a, _ in glyphs), xmax, n),
        b"maxp": sfnt_writer.maxp_table(n, maxpts, maxcont),
        b"cmap": sfnt_writer.cmap_format4(mapping),
        b"hmtx": b"".join(struct.pack(">Hh", a, 0) for a, _ in glyphs),
        b"loca": sfnt_writer.loca_table(records),
        b"glyf": b"".join(records),
    })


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
