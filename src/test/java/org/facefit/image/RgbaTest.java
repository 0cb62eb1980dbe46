package org.facefit.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.Test;

class RgbaTest {
    /** Bilinear interpolation of 8-bit channels is exact up to double rounding. */
    static final double TOL_SAMPLE = 1e-9;

    @Test
    void packedPixelsRoundTripThroughTheBands() {
        int[] argb = {0x80123456, 0xFF000000, 0x00FFFFFF, 0xFFC86432, 0x7F010203, 0xFFFFFFFF};
        InterleavedU8 img = Rgba.fromArgb(3, 2, argb);
        assertEquals(4, img.numBands);
        assertEquals(0x12, img.getBand(0, 0, 0), "band 0 is red");
        assertEquals(0x80, img.getBand(0, 0, 3), "band 3 is alpha");
        assertArrayEquals(argb, Rgba.toArgb(img));
        assertEquals(0xFFC86432, Rgba.get(img, 0, 1));
        assertFalse(Rgba.isOpaque(img));
        assertTrue(Rgba.isOpaque(Rgba.create(2, 2)));
        assertEquals(0xFF000000, Rgba.get(Rgba.create(2, 2), 1, 1), "a new image is opaque black");
    }

    @Test
    void setRgbClampsAndOutsidePixelsThrow() {
        InterleavedU8 img = Rgba.create(2, 2);
        Rgba.setRgb(img, 1, 0, 300, -5, 128);
        assertEquals(0xFFFF0080, Rgba.get(img, 1, 0));
        assertThrows(IndexOutOfBoundsException.class, () -> Rgba.get(img, 2, 0));
        assertThrows(IllegalArgumentException.class, () -> Rgba.fromArgb(2, 2, new int[3]));
    }

    @Test
    void bilinearSampleInterpolatesBetweenPixelCentres() {
        InterleavedU8 img = Rgba.fromArgb(2, 1, new int[] {0xFF000000, 0xFFC86432});
        double[] c = Rgba.sample(img, 0.25, 0, new double[4]);
        assertEquals(0.25 * 0xC8, c[0], TOL_SAMPLE);
        assertEquals(0.25 * 0x64, c[1], TOL_SAMPLE);
        assertEquals(0.25 * 0x32, c[2], TOL_SAMPLE);
        assertEquals(255, c[3], TOL_SAMPLE);
        assertEquals(0xFFC86432, Rgba.sample(img, 5, 3), "outside positions clamp to the border");
        assertEquals(0xFF000000, Rgba.sampleUv(img, 0, 0.5), "u = 0 is the left edge");
        assertEquals(0xFF000000, Rgba.sample(img, Double.NaN, 0), "NaN clamps, never throws");
    }
}
