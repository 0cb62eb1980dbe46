package org.facefit.image;

import static org.junit.jupiter.api.Assertions.assertEquals;

import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.Test;

class PixelFontTest {
    @Test
    void glyphsAreDrawnScaledAndClipped() {
        InterleavedU8 img = Rgba.create(40, 20);
        Draw.fillRect(img, 0, 0, 40, 20, 0xFFFFFF);
        PixelFont.draw(img, 1, 1, "-", 2, 0x000000);
        // '-' is one row of five pixels at row 3: 10 × 2 image pixels at scale 2
        assertEquals(20, count(img, 0xFF000000));
        assertEquals(0xFF000000, Rgba.get(img, 1, 7));
        assertEquals(0xFF000000, Rgba.get(img, 10, 8));
        assertEquals(0xFFFFFFFF, Rgba.get(img, 11, 7));
        PixelFont.draw(img, 36, 15, "8", 3, 0x000000);   // mostly outside: no exception
        assertEquals(11, PixelFont.width("ab", 1));
        assertEquals(0, PixelFont.width("", 3));
    }

    @Test
    void lowerCaseIsUpperCaseAndUnknownIsBlank() {
        InterleavedU8 a = Rgba.create(12, 9), b = Rgba.create(12, 9), c = Rgba.create(12, 9);
        PixelFont.draw(a, 0, 0, "q", 1, 0x102030);
        PixelFont.draw(b, 0, 0, "Q", 1, 0x102030);
        PixelFont.draw(c, 0, 0, "\u03c3", 1, 0x102030);
        assertEquals(count(a, 0xFF102030), count(b, 0xFF102030));
        assertEquals(0, count(c, 0xFF102030));
    }

    @Test
    void lineJoinsItsEnds() {
        InterleavedU8 img = Rgba.create(10, 10);
        Draw.line(img, 1, 8, 8, 2, 1, 0xFF0000);
        assertEquals(0xFFFF0000, Rgba.get(img, 1, 8));
        assertEquals(0xFFFF0000, Rgba.get(img, 8, 2));
        assertEquals(8, count(img, 0xFFFF0000));
    }

    private static int count(InterleavedU8 img, int argb) {
        int n = 0;
        for (int y = 0; y < img.height; y++) for (int x = 0; x < img.width; x++) if (Rgba.get(img, x, y) == argb) n++;
        return n;
    }
}
