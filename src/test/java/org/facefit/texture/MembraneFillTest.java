package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import org.junit.jupiter.api.Test;

class MembraneFillTest {
    /** Rounding to 8 bits and the finite number of sweeps: a harmonic fill of a linear ramp stays within 2 levels of it. */
    static final int TOL_RAMP = 2;

    @Test
    void constantBorderGivesTheConstant() {
        int w = 40, h = 30;
        int[] img = new int[w * h];
        boolean[] known = new boolean[w * h], hole = new boolean[w * h];
        for (int i = 0; i < img.length; i++) {
            int x = i % w, y = i / w;
            boolean in = x >= 10 && x < 30 && y >= 5 && y < 25;
            hole[i] = in;
            known[i] = !in;
            img[i] = in ? 0xFFFFFFFF : 0xFF336699;
        }
        assertEquals(400, MembraneFill.fill(img, w, h, known, hole, MembraneFill.DEFAULT_SWEEPS));
        for (int i = 0; i < img.length; i++) assertEquals(0xFF336699, img[i], "pixel " + i);
    }

    @Test
    void linearRampIsReproducedInAHole() {
        // a harmonic function is determined by its border: a linear ramp in x stays a linear ramp
        int w = 64, h = 16;
        int[] img = new int[w * h];
        boolean[] known = new boolean[w * h], hole = new boolean[w * h];
        for (int i = 0; i < img.length; i++) {
            int x = i % w, y = i / w;
            int g = 2 * x + 40;
            boolean in = x >= 8 && x < 56 && y >= 1 && y < 15;
            hole[i] = in;
            known[i] = !in;
            img[i] = in ? 0xFF000000 : 0xFF000000 | (g << 16) | (g << 8) | g;
        }
        MembraneFill.fill(img, w, h, known, hole, 2000);
        for (int i = 0; i < img.length; i++) {
            int x = i % w;
            assertEquals(2 * x + 40, (img[i] >>> 8) & 0xFF, TOL_RAMP, "pixel " + x + "," + i / w);
        }
    }

    @Test
    void overlappingMasksAreRefused() {
        boolean[] both = {true};
        assertThrows(IllegalArgumentException.class, () -> MembraneFill.fill(new int[1], 1, 1, both, both, 1));
    }
}
