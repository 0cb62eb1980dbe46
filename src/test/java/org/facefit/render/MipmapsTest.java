package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import org.junit.jupiter.api.Test;

class MipmapsTest {
    @Test
    void levelSidesHalveDownToOne() {
        assertEquals(256, Mipmaps.half(512));
        assertEquals(2, Mipmaps.half(5));
        assertEquals(1, Mipmaps.half(1));
    }

    @Test
    void eachChannelIsTheRoundedMeanOfFour() {
        int a = 0xFF000000, b = 0xFF0000FF, c = 0xFF00FF00, d = 0xFFFF0001;
        // red (0+0+0+255)/4 = 63.75 → 64; green 255/4 → 64; blue (255+1)/4 = 64; alpha stays 255
        assertEquals(0xFF404040, Mipmaps.mean(a, b, c, d));
        assertEquals(0x80808080, Mipmaps.mean(0x80808080, 0x80808080, 0x80808080, 0x80808080));
    }

    @Test
    void oddSidesRepeatTheLastRowAndColumn() {
        // 3 × 3, one bright pixel in the last column of the last row: it falls in the 2 × 2 block of
        // level pixel (0, 0) only through the repeated edge, which a 3 → 1 side does not reach.
        int[] img = new int[9];
        java.util.Arrays.fill(img, 0xFF000000);
        img[8] = 0xFFFFFFFF;
        int[] level = Mipmaps.halve(img, 3, 3);
        assertArrayEquals(new int[] {0xFF000000}, level);
        // 1 × 2: the two rows averaged into one pixel
        assertArrayEquals(new int[] {0xFF808080}, Mipmaps.halve(new int[] {0xFF000000, 0xFFFFFFFF}, 1, 2));
    }

    @Test
    void aChainOfA512TextureEndsAtOnePixelWithTheImageMean() {
        int w = 512, h = 256;
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) px[i] = (i % w) < w / 2 ? 0xFF000000 : 0xFFFFFFFF;
        int levels = 0;
        while (w > 1 || h > 1) {
            px = Mipmaps.halve(px, w, h);
            w = Mipmaps.half(w);
            h = Mipmaps.half(h);
            levels++;
        }
        assertEquals(9, levels);
        int grey = px[0] & 255;
        assertTrue(Math.abs(grey - 128) <= 1, "the 1 × 1 level is the mean grey: " + grey);
    }
}
