package org.facefit.image.io;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import java.util.zip.CRC32;
import javax.imageio.ImageIO;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The image file adapter: exact samples of every PNG kind, JPEG and BMP, one-line errors, atomic writes. */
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
        InterleavedU8 core = ImageFiles.read(f);
        int[] expected = ref.getRGB(0, 0, 29, 17, null, 0, 29);
        assertArrayEquals(expected, Rgba.toArgb(core), "type " + type);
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
        InterleavedU8 core = ImageFiles.read(f);
        for (int x = 0; x < 13; x++) {
            for (int y = 0; y < 7; y++) {
                int g = (x * 19 + y * 3) & 0xFF;
                assertEquals(0xFF000000 | g << 16 | g << 8 | g, Rgba.get(core, x, y), "x=" + x + " y=" + y);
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
        InterleavedU8 core = ImageFiles.read(f);
        for (int x = 0; x < 10; x++) {
            int hi = (x * 6000 + 100) >>> 8;
            assertEquals(0xFF000000 | hi << 16 | hi << 8 | hi, Rgba.get(core, x, 1), "x=" + x);
        }
    }

    @Test
    void coreEncodedPngReadsBackInImageIo() throws IOException {
        InterleavedU8 img = ImageFiles.fromBufferedImage(pattern(BufferedImage.TYPE_INT_ARGB, 40, 30));
        Path f = dir.resolve("core.png");
        ImageFiles.writePng(img, f);
        BufferedImage back = ImageIO.read(f.toFile());
        assertArrayEquals(Rgba.toArgb(img), back.getRGB(0, 0, 40, 30, null, 0, 40));
    }

    @Test
    void jpegAndBmpAreRead() throws IOException {
        BufferedImage b = new BufferedImage(32, 32, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < 32; y++) for (int x = 0; x < 32; x++) b.setRGB(x, y, (x * 8) << 16 | (y * 8) << 8 | 128);
        Path jpg = dir.resolve("a.jpg"), bmp = dir.resolve("a.bmp");
        ImageIO.write(b, "jpeg", jpg.toFile());
        ImageIO.write(b, "bmp", bmp.toFile());
        assertArrayEquals(b.getRGB(0, 0, 32, 32, null, 0, 32), Rgba.toArgb(ImageFiles.read(bmp)));
        InterleavedU8 j = ImageFiles.read(jpg);
        int px = Rgba.get(j, 16, 16);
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
        assertThrows(NoSuchFileException.class, () -> ImageFiles.read(dir.resolve("none.png")));
    }

    @Test
    void embeddedPhotoDecodesLikeImageIo() throws IOException {
        byte[] png;
        try (var in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            png = in.readAllBytes();
        }
        InterleavedU8 core = ImageFiles.read(new ByteArrayInputStream(png), "embedded photo");
        BufferedImage ref = ImageIO.read(new ByteArrayInputStream(png));
        assertEquals(ref.getWidth(), core.width);
        assertEquals(ref.getHeight(), core.height);
        assertArrayEquals(ref.getRGB(0, 0, ref.getWidth(), ref.getHeight(), null, 0, ref.getWidth()), Rgba.toArgb(core));
    }

    static InterleavedU8 randomImage(int w, int h, boolean alpha, long seed) {
        Random r = new Random(seed);
        int[] px = new int[w * h];
        for (int i = 0; i < px.length; i++) {
            int base = (i % w) * 3 + (i / w) * 5;
            int rgb = r.nextInt(4) == 0 ? r.nextInt(1 << 24) : ((base & 0xFF) << 16) | (((base * 2) & 0xFF) << 8) | ((base * 7) & 0xFF);
            px[i] = ((alpha ? r.nextInt(256) : 255) << 24) | rgb;
        }
        return Rgba.fromArgb(w, h, px);
    }

    private byte[] pngBytes(InterleavedU8 img) throws IOException {
        Path f = dir.resolve("bytes.png");
        ImageFiles.writePng(img, f);
        return Files.readAllBytes(f);
    }

    @Test
    void opaqueImageRoundTripsExactlyAsRgb() throws IOException {
        InterleavedU8 img = randomImage(37, 23, false, 1);
        Path f = dir.resolve("rgb.png");
        ImageFiles.write(img, f);
        InterleavedU8 back = ImageFiles.read(f);
        assertEquals(37, back.width);
        assertEquals(23, back.height);
        assertArrayEquals(Rgba.toArgb(img), Rgba.toArgb(back));
        assertEquals(2, Files.readAllBytes(f)[25], "opaque images are written as RGB (colour type 2)");
    }

    @Test
    void translucentImageRoundTripsExactlyAsRgba() throws IOException {
        InterleavedU8 img = randomImage(64, 5, true, 2);
        byte[] png = pngBytes(img);
        assertEquals(6, png[25], "colour type RGBA");
        assertArrayEquals(Rgba.toArgb(img), Rgba.toArgb(ImageFiles.read(new ByteArrayInputStream(png), "mem")));
        InterleavedU8 one = Rgba.fromArgb(1, 1, new int[] {0x80123456});
        assertArrayEquals(Rgba.toArgb(one), Rgba.toArgb(ImageFiles.read(new ByteArrayInputStream(pngBytes(one)), "mem")));
    }

    @Test
    void jpegAndBmpAreWrittenByExtension() throws IOException {
        InterleavedU8 img = randomImage(16, 16, false, 3);
        Path bmp = dir.resolve("w.bmp"), jpg = dir.resolve("w.jpg");
        ImageFiles.write(img, bmp);
        ImageFiles.write(img, jpg);
        assertArrayEquals(Rgba.toArgb(img), Rgba.toArgb(ImageFiles.read(bmp)), "BMP is lossless");
        assertEquals("BM", new String(Files.readAllBytes(bmp), 0, 2, java.nio.charset.StandardCharsets.US_ASCII));
        byte[] j = Files.readAllBytes(jpg);
        assertTrue((j[0] & 0xFF) == 0xFF && (j[1] & 0xFF) == 0xD8, "a JPEG starts with SOI");
    }

    @Test
    void writeReplacesAtomicallyAndLeavesNoTempFile() throws IOException {
        Path f = dir.resolve("a.png");
        ImageFiles.writePng(randomImage(4, 4, false, 4), f);
        ImageFiles.writePng(randomImage(5, 5, false, 5), f);
        assertEquals(5, ImageFiles.read(f).width);
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "only the PNG remains");
        }
    }

    @Test
    void badSignatureNamesTheSource() {
        ImageFormatException e = assertThrows(ImageFormatException.class,
                () -> ImageFiles.read(new ByteArrayInputStream("GIF87x....".getBytes()), "x.png"));
        assertTrue(e.getMessage().startsWith("x.png: not an image"), e.getMessage());
    }

    @Test
    void truncatedFileIsReportedOnOneLine() throws IOException {
        byte[] png = pngBytes(randomImage(20, 20, false, 7));
        Path f = dir.resolve("t.png");
        Files.write(f, Arrays.copyOf(png, png.length - 40));
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> ImageFiles.read(f));
        assertTrue(e.getMessage().startsWith(f + ": "), e.getMessage());
        assertTrue(e.getMessage().contains("truncated"), e.getMessage());
        assertTrue(!e.getMessage().contains("\n"), "one line");
    }

    @Test
    void truncatedJpegIsAnError() throws IOException {
        Path full = dir.resolve("full.jpg"), cut = dir.resolve("cut.jpg");
        ImageFiles.write(randomImage(64, 64, false, 8), full);
        byte[] j = Files.readAllBytes(full);
        Files.write(cut, Arrays.copyOf(j, j.length / 2));
        ImageFormatException e = assertThrows(ImageFormatException.class, () -> ImageFiles.read(cut));
        assertTrue(e.getMessage().startsWith(cut + ": truncated"), e.getMessage());
    }

    /** A PNG whose header claims {@code w} × {@code h} pixels, followed by no image data. */
    static byte[] pngHeaderOnly(int w, int h) {
        byte[] b = new byte[8 + 25];
        byte[] sig = {(byte) 137, 80, 78, 71, 13, 10, 26, 10};
        System.arraycopy(sig, 0, b, 0, 8);
        int[] ihdr = {0, 0, 0, 13, 'I', 'H', 'D', 'R', w >>> 24, w >>> 16, w >>> 8, w, h >>> 24, h >>> 16, h >>> 8, h, 8, 2, 0, 0, 0};
        for (int i = 0; i < ihdr.length; i++) b[8 + i] = (byte) ihdr[i];
        CRC32 crc = new CRC32();
        crc.update(b, 12, 17);
        long c = crc.getValue();
        for (int i = 0; i < 4; i++) b[29 + i] = (byte) (c >>> (24 - 8 * i));
        return b;
    }

    @Test
    void hugeHeaderIsRefusedBeforeAnyPixelIsAllocated() {
        ImageFormatException e = assertThrows(ImageFormatException.class,
                () -> ImageFiles.read(new ByteArrayInputStream(pngHeaderOnly(1 << 20, 1 << 20)), "bomb.png"));
        assertTrue(e.getMessage().startsWith("bomb.png: image of 1048576x1048576 pixels is too large"), e.getMessage());
    }

    @Test
    void randomMutationsGiveImagesOrFormatErrorsOnly() throws IOException {
        byte[] png = pngBytes(randomImage(16, 16, true, 8));
        Random r = new Random(9);
        for (int k = 0; k < 300; k++) {
            byte[] m = png.clone();
            int flips = 1 + r.nextInt(4);
            for (int i = 0; i < flips; i++) m[r.nextInt(m.length)] = (byte) r.nextInt(256);
            try {
                ImageFiles.read(new ByteArrayInputStream(m), "m.png");
            } catch (ImageFormatException expected) {
                assertTrue(expected.getMessage().startsWith("m.png: ") && !expected.getMessage().contains("\n"), expected.getMessage());
            } catch (IOException other) {
                throw new AssertionError("unexpected " + other, other);
            }
        }
    }
}
