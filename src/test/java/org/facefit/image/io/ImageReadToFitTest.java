package org.facefit.image.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Random;
import javax.imageio.ImageIO;
import org.facefit.image.Downsample;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Reading reduced ({@link ImageFiles#readToFit}): each output pixel the rounded mean of its block of
 * the full image, the blocks of the last row and column clipped; the sizes of {@link Downsample#toFit};
 * the file's size reported; the limits checked against the file's size, not the reduced one.
 */
class ImageReadToFitTest {
    @TempDir
    Path dir;

    private Path png(int w, int h, boolean alpha) throws IOException {
        BufferedImage b = new BufferedImage(w, h, alpha ? BufferedImage.TYPE_INT_ARGB : BufferedImage.TYPE_INT_RGB);
        Random r = new Random(w * 131L + h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) b.setRGB(x, y, alpha ? r.nextInt() : r.nextInt() | 0xFF000000);
        Path p = dir.resolve(w + "x" + h + (alpha ? "a" : "") + ".png");
        ImageIO.write(b, "png", p.toFile());
        return p;
    }

    /** The block mean the reduction promises, computed directly from the full image. */
    private static int blockMean(InterleavedU8 full, int ox, int oy, int f, int band) {
        long sum = 0;
        int n = 0;
        for (int y = oy * f; y < Math.min(full.height, (oy + 1) * f); y++) {
            for (int x = ox * f; x < Math.min(full.width, (ox + 1) * f); x++, n++) sum += full.data[full.getIndex(x, y) + band] & 0xFF;
        }
        return (int) Math.floor((double) sum / n + 0.5);
    }

    private void assertReducedIsBlockMean(int w, int h, int maxSide, boolean alpha) throws IOException {
        Path p = png(w, h, alpha);
        InterleavedU8 full = ImageFiles.read(p);
        ImageFiles.Fitted fit = ImageFiles.readToFit(p, maxSide);
        InterleavedU8 expectedSize = Downsample.toFit(full, maxSide);
        assertEquals(expectedSize.width, fit.image().width, "width as Downsample.toFit");
        assertEquals(expectedSize.height, fit.image().height, "height as Downsample.toFit");
        assertEquals(w, fit.fileWidth());
        assertEquals(h, fit.fileHeight());
        int f = RasterRgba.factorToFit(w, h, maxSide);
        for (int y = 0; y < fit.image().height; y++) {
            for (int x = 0; x < fit.image().width; x++) {
                for (int band = 0; band < Rgba.BANDS; band++) {
                    assertEquals(blockMean(full, x, y, f, band), fit.image().data[fit.image().getIndex(x, y) + band] & 0xFF,
                            "pixel " + x + "," + y + " band " + band);
                }
            }
        }
    }

    @Test
    void evenSidesAreBlockMeans() throws IOException {
        assertReducedIsBlockMean(64, 32, 16, false);
    }

    @Test
    void oddSidesClipTheLastBlocks() throws IOException {
        assertReducedIsBlockMean(37, 23, 10, true);
    }

    @Test
    void anImageThatFitsIsReadAsIs() throws IOException {
        Path p = png(20, 12, true);
        ImageFiles.Fitted fit = ImageFiles.readToFit(p, 20);
        assertFalse(fit.reduced());
        InterleavedU8 full = ImageFiles.read(p);
        assertEquals(Rgba.toArgb(full).length, Rgba.toArgb(fit.image()).length);
        for (int i = 0; i < full.data.length; i++) assertEquals(full.data[i], fit.image().data[i], "byte " + i);
        assertEquals(1.0, fit.scaleX());
    }

    @Test
    void scalesAreOutputPixelsPerFilePixel() throws IOException {
        ImageFiles.Fitted fit = ImageFiles.readToFit(png(40, 30, false), 16);
        assertTrue(fit.reduced());
        assertEquals(10, fit.image().width);
        assertEquals(8, fit.image().height);
        assertEquals(10 / 40.0, fit.scaleX());
        assertEquals(8 / 30.0, fit.scaleY());
    }

    @Test
    void theLimitIsTheFilesSizeNotTheReducedOne() throws IOException {
        Path bomb = dir.resolve("bomb.png");
        java.nio.file.Files.write(bomb, ImageFilesTest.pngHeaderOnly(8193, 8192));
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> ImageFiles.readToFit(bomb, 64));
        assertTrue(e.getMessage().contains("too large"), e.getMessage());
    }
}
