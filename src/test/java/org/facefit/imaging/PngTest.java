package org.facefit.imaging;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PngTest {
    /** Bilinear interpolation of 8-bit channels is exact up to double rounding. */
    static final double TOL_SAMPLE = 1e-9;

    @TempDir
    Path dir;

    static RgbImage randomImage(int w, int h, boolean alpha, long seed) {
        Random r = new Random(seed);
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) {
            // mix smooth gradients (exercising the Sub/Up/Paeth filters) with noise
            int base = (i % w) * 3 + (i / w) * 5;
            int rgb = r.nextInt(4) == 0 ? r.nextInt(1 << 24) : ((base & 0xFF) << 16) | (((base * 2) & 0xFF) << 8) | ((base * 7) & 0xFF);
            px[i] = ((alpha ? r.nextInt(256) : 255) << 24) | rgb;
        }
        return new RgbImage(w, h, px);
    }

    @Test
    void opaqueImageRoundTripsExactly() throws IOException {
        RgbImage img = randomImage(37, 23, false, 1);
        Path f = dir.resolve("rgb.png");
        Png.write(img, f);
        RgbImage back = Png.read(f);
        assertEquals(37, back.width());
        assertEquals(23, back.height());
        assertArrayEquals(img.argb(), back.argb());
        assertEquals(2, Files.readAllBytes(f)[25], "opaque images are written as RGB (colour type 2)");
    }

    @Test
    void translucentImageRoundTripsExactly() throws IOException {
        RgbImage img = randomImage(64, 5, true, 2);
        byte[] png = Png.encode(img);
        assertEquals(6, png[25], "colour type RGBA");
        assertArrayEquals(img.argb(), Png.decode(png, "mem").argb());
    }

    @Test
    void largeImageSpansSeveralIdatChunks() throws IOException {
        RgbImage img = randomImage(300, 300, true, 3);
        assertArrayEquals(img.argb(), Png.decode(Png.encode(img), "mem").argb());
    }

    @Test
    void onePixelImage() throws IOException {
        RgbImage img = new RgbImage(1, 1, new int[] {0x80123456});
        assertArrayEquals(img.argb(), Png.decode(Png.encode(img), "mem").argb());
    }

    @Test
    void writeReplacesAtomicallyAndLeavesNoTempFile() throws IOException {
        Path f = dir.resolve("a.png");
        Png.write(randomImage(4, 4, false, 4), f);
        Png.write(randomImage(5, 5, false, 5), f);
        assertEquals(5, Png.read(f).width());
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "only the PNG remains");
        }
    }

    @Test
    void badSignatureNamesFileAndByte() {
        ImageFormatException e = assertThrows(ImageFormatException.class,
                () -> Png.decode("GIF89a....".getBytes(), "x.png"));
        assertTrue(e.getMessage().startsWith("x.png, byte 0: not a PNG"), e.getMessage());
    }

    @Test
    void corruptCrcIsReportedAtTheChunk() {
        byte[] png = Png.encode(randomImage(8, 8, false, 6));
        png[8 + 8 + 3] ^= 1; // inside IHDR data (chunk starts at byte 8)
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> Png.decode(png, "c.png"));
        assertEquals(8, e.byteOffset());
        assertTrue(e.problem().contains("CRC"), e.getMessage());
    }

    @Test
    void truncatedFileIsReported() {
        byte[] png = Png.encode(randomImage(20, 20, false, 7));
        byte[] cut = java.util.Arrays.copyOf(png, png.length - 20);
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> Png.decode(cut, "t.png"));
        assertTrue(e.getMessage().startsWith("t.png, byte "), e.getMessage());
    }

    @Test
    void randomMutationsGiveImagesOrFormatErrorsOnly() {
        byte[] png = Png.encode(randomImage(16, 16, true, 8));
        Random r = new Random(9);
        for (int k = 0; k < 300; k++) {
            byte[] m = png.clone();
            int flips = 1 + r.nextInt(4);
            for (int i = 0; i < flips; i++) m[r.nextInt(m.length)] = (byte) r.nextInt(256);
            try {
                Png.decode(m, "m.png");
            } catch (ImageFormatException expected) {
                // the only allowed failure
            } catch (IOException other) {
                throw new AssertionError("unexpected " + other, other);
            }
        }
    }

    @Test
    void bilinearSampleInterpolatesBetweenPixelCentres() {
        RgbImage img = new RgbImage(2, 1, new int[] {0xFF000000, 0xFFC86432});
        double[] c = img.sample(0.25, 0, new double[4]);
        assertEquals(0.25 * 0xC8, c[0], TOL_SAMPLE);
        assertEquals(0.25 * 0x64, c[1], TOL_SAMPLE);
        assertEquals(0.25 * 0x32, c[2], TOL_SAMPLE);
        assertEquals(255, c[3], TOL_SAMPLE);
        assertEquals(0xFFC86432, img.sample(5, 3), "outside positions clamp to the border");
        assertEquals(0xFF000000, img.sampleUv(0, 0.5), "u = 0 is the left edge");
        assertEquals(0xFF000000, img.sample(Double.NaN, 0), "NaN clamps, never throws");
    }
}
