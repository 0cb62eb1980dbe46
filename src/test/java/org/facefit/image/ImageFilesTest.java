package org.facefit.image;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import javax.imageio.ImageIO;
import org.facefit.imaging.ImageFormatException;
import org.facefit.imaging.Png;
import org.facefit.imaging.RgbImage;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The core PNG decoder against files written by javax.imageio (an independent encoder). */
class ImageFilesTest {
    /** JPEG is lossy: a smooth gradient survives within this many 8-bit levels per channel. */
    static final int TOL_JPEG_LEVELS = 12;

    @TempDir
    Path dir;

    private static BufferedImage pattern(int type, int w, int h) {
        BufferedImage b = new BufferedImage(w, h, type);
        Random r = new Random(w * 31L + h);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                int a = type == BufferedImage.TYPE_INT_ARGB ? r.nextInt(256) : 255;
                b.setRGB(x, y, (a << 24) | ((x * 9) & 0xFF) << 16 | ((y * 7) & 0xFF) << 8 | r.nextInt(256));
            }
        }
        return b;
    }

    private void assertCoreDecodesLikeImageIo(int type) throws IOException {
        BufferedImage b = pattern(type, 29, 17);
        Path f = dir.resolve("t" + type + ".png");
        assertTrue(ImageIO.write(b, "png", f.toFile()));
        BufferedImage ref = ImageIO.read(f.toFile());
        RgbImage core = Png.read(f);
        int[] expected = ref.getRGB(0, 0, 29, 17, null, 0, 29);
        assertArrayEquals(expected, core.argb(), "type " + type);
    }

    @Test
    void rgb() throws IOException { assertCoreDecodesLikeImageIo(BufferedImage.TYPE_INT_RGB); }

    @Test
    void rgba() throws IOException { assertCoreDecodesLikeImageIo(BufferedImage.TYPE_INT_ARGB); }

    @Test
    void gray8() throws IOException {
        // ImageIO's getRGB treats gray as linear and gamma-converts it; PNG gray samples are stored
        // values, so compare with the raster samples instead.
        BufferedImage b = new BufferedImage(13, 7, BufferedImage.TYPE_BYTE_GRAY);
        for (int x = 0; x < 13; x++) for (int y = 0; y < 7; y++) b.getRaster().setSample(x, y, 0, (x * 19 + y * 3) & 0xFF);
        Path f = dir.resolve("g8.png");
        ImageIO.write(b, "png", f.toFile());
        RgbImage core = Png.read(f);
        for (int x = 0; x < 13; x++) {
            for (int y = 0; y < 7; y++) {
                int g = (x * 19 + y * 3) & 0xFF;
                assertEquals(0xFF000000 | g << 16 | g << 8 | g, core.get(x, y), "x=" + x + " y=" + y);
            }
        }
    }

    @Test
    void palette() throws IOException { assertCoreDecodesLikeImageIo(BufferedImage.TYPE_BYTE_INDEXED); }

    @Test
    void oneBit() throws IOException { assertCoreDecodesLikeImageIo(BufferedImage.TYPE_BYTE_BINARY); }

    @Test
    void gray16ReducedToHighByte() throws IOException {
        BufferedImage b = new BufferedImage(10, 3, BufferedImage.TYPE_USHORT_GRAY);
        for (int x = 0; x < 10; x++) for (int y = 0; y < 3; y++) b.getRaster().setSample(x, y, 0, x * 6000 + y * 100);
        Path f = dir.resolve("g16.png");
        ImageIO.write(b, "png", f.toFile());
        RgbImage core = Png.read(f);
        for (int x = 0; x < 10; x++) {
            int hi = (x * 6000 + 100) >>> 8;
            assertEquals(0xFF000000 | hi << 16 | hi << 8 | hi, core.get(x, 1), "x=" + x);
        }
    }

    @Test
    void coreEncodedPngReadsBackInImageIo() throws IOException {
        RgbImage img = ImageFiles.fromBufferedImage(pattern(BufferedImage.TYPE_INT_ARGB, 40, 30));
        Path f = dir.resolve("core.png");
        ImageFiles.writePng(img, f);
        BufferedImage back = ImageIO.read(f.toFile());
        assertArrayEquals(img.argb(), back.getRGB(0, 0, 40, 30, null, 0, 40));
    }

    @Test
    void jpegAndBmpAreRead() throws IOException {
        BufferedImage b = new BufferedImage(32, 32, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 32; y++) for (int x = 0; x < 32; x++) b.setRGB(x, y, (x * 8) << 16 | (y * 8) << 8 | 128);
        Path jpg = dir.resolve("a.jpg"), bmp = dir.resolve("a.bmp");
        ImageIO.write(b, "jpeg", jpg.toFile());
        ImageIO.write(b, "bmp", bmp.toFile());
        assertArrayEquals(b.getRGB(0, 0, 32, 32, null, 0, 32), ImageFiles.read(bmp).argb());
        RgbImage j = ImageFiles.read(jpg);
        int px = j.get(16, 16);
        assertTrue(Math.abs(((px >> 16) & 0xFF) - 128) <= TOL_JPEG_LEVELS, Integer.toHexString(px));
    }

    @Test
    void garbageFileNamesTheFile() throws IOException {
        Path f = dir.resolve("junk.jpg");
        Files.write(f, new byte[] {1, 2, 3, 4, 5});
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> ImageFiles.read(f));
        assertTrue(e.getMessage().startsWith(f.toString() + ": "), e.getMessage());
    }

    @Test
    void missingFile() {
        assertThrows(java.nio.file.NoSuchFileException.class, () -> ImageFiles.read(dir.resolve("none.png")));
    }

    @Test
    void embeddedPhotoDecodesLikeImageIo() throws IOException {
        byte[] png;
        try (var in = org.facefit.data.EmbeddedData.open(org.facefit.data.EmbeddedData.PHOTO_PNG)) {
            png = in.readAllBytes();
        }
        RgbImage core = Png.decode(png, "embedded photo");
        BufferedImage ref = ImageIO.read(new java.io.ByteArrayInputStream(png));
        assertEquals(ref.getWidth(), core.width());
        assertEquals(ref.getHeight(), core.height());
        assertArrayEquals(ref.getRGB(0, 0, ref.getWidth(), ref.getHeight(), null, 0, ref.getWidth()), core.argb());
    }
}
