package org.facefit.render;

/**
 * The digits of point labels as a 3×5 bitmap font in a 4×6 cell (one column and row of spacing), read
 * by {@link Shaders#LABEL_FS}: one int per digit, rows top to bottom, bit 14 = top left.
 */
final class LabelFont {
    static final int[] GLYPHS = {
        glyph("111", "101", "101", "101", "111"), glyph("010", "110", "010", "010", "111"),
        glyph("111", "001", "111", "100", "111"), glyph("111", "001", "111", "001", "111"),
        glyph("101", "101", "111", "001", "001"), glyph("111", "100", "111", "001", "111"),
        glyph("111", "100", "111", "101", "111"), glyph("111", "001", "001", "001", "001"),
        glyph("111", "101", "111", "101", "111"), glyph("111", "101", "111", "001", "111"),
    };

    private LabelFont() {
    }

    private static int glyph(String... rows) {
        return Integer.parseInt(String.join("", rows), 2);
    }
}
