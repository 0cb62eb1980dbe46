package org.facefit.image.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.awt.image.BufferedImage;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.time.Duration;
import java.util.Arrays;
import java.util.Random;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;

/**
 * Seeded mutations of valid PNG, JPEG and BMP files (byte flips, truncation, a chunk's length or the
 * header's size changed, random garbage) thrown at {@link ImageFiles#read}: every outcome is an
 * image within the limits or an {@link ImageFormatException} with a one-line message naming the
 * source, never another exception, never a hang.
 */
class ImageReaderFuzzTest {
    static final long SEED = 20261222L;
    static final int CASES_PER_SOURCE = 150;
    /** The whole run must finish in this time (a hang guard, not a performance assertion). */
    static final Duration HANG_GUARD = Duration.ofSeconds(25);

    private int images, errors;

    private static byte[] encode(String format, int w, int h, int type) throws IOException {
        BufferedImage b = new BufferedImage(w, h, type);
        Random r = new Random(w * 31L + h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) b.setRGB(x, y, 0xFF000000 | r.nextInt(1 << 24));
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        assertTrue(ImageIO.write(b, format, o), format);
        return o.toByteArray();
    }

    private void feed(byte[] data, String kind) {
        try {
            InterleavedU8 img = ImageFiles.read(new ByteArrayInputStream(data), "fuzz");
            assertTrue((long) img.width * img.height <= ImageFiles.MAX_PIXELS);
            images++;
        } catch (ImageFormatException e) {
            assertTrue(e.getMessage().startsWith("fuzz"), e.getMessage());
            assertTrue(!e.getMessage().contains("\n"), "one-line message: " + e.getMessage());
            errors++;
        } catch (IOException e) {
            throw new AssertionError(kind + ": an IOException that is no ImageFormatException: " + e, e);
        } catch (RuntimeException | OutOfMemoryError | StackOverflowError e) {
            throw new AssertionError(kind + ": reader threw " + e, e);
        }
    }

    private static byte[] mutate(byte[] src, Random r) {
        byte[] out = src.clone();
        switch (r.nextInt(5)) {
            case 0 -> {
                int k = 1 + r.nextInt(8);
                for (int i = 0; i < k; i++) out[r.nextInt(out.length)] = (byte) r.nextInt(256);
                return out;
            }
            case 1 -> {
                return Arrays.copyOf(src, r.nextInt(src.length + 1));
            }
            case 2 -> { // a 32-bit big-endian field near the start set to a huge or odd value (PNG chunk lengths, IHDR size)
                int at = 8 + r.nextInt(Math.min(40, out.length - 12));
                ByteBuffer.wrap(out).putInt(at, r.nextBoolean() ? Integer.MAX_VALUE - r.nextInt(100) : r.nextInt());
                return out;
            }
            case 3 -> { // a 32-bit little-endian field near the start (BMP width/height/offsets)
                int at = 2 + r.nextInt(Math.min(40, out.length - 6));
                ByteBuffer.wrap(out).order(java.nio.ByteOrder.LITTLE_ENDIAN).putInt(at, r.nextInt());
                return out;
            }
            default -> {
                int from = r.nextInt(out.length);
                for (int i = from; i < Math.min(out.length, from + 64); i++) out[i] = (byte) r.nextInt(256);
                return out;
            }
        }
    }

    @Test
    void mutatedImagesGiveAnImageOrOneLineError() {
        assertTimeoutPreemptively(HANG_GUARD, () -> {
            Random r = new Random(SEED);
            byte[][] sources = {
                encode("png", 23, 17, BufferedImage.TYPE_INT_RGB), encode("png", 16, 16, BufferedImage.TYPE_INT_ARGB),
                encode("png", 9, 31, BufferedImage.TYPE_BYTE_GRAY), encode("jpeg", 40, 24, BufferedImage.TYPE_INT_RGB),
                encode("bmp", 19, 13, BufferedImage.TYPE_INT_RGB),
            };
            String[] kinds = {"png rgb", "png rgba", "png grey", "jpeg", "bmp"};
            for (int s = 0; s < sources.length; s++) {
                feed(sources[s], kinds[s]);
                for (int i = 0; i < CASES_PER_SOURCE; i++) feed(mutate(sources[s], r), kinds[s]);
            }
            for (int i = 0; i < 100; i++) {
                byte[] garbage = new byte[r.nextInt(300)];
                r.nextBytes(garbage);
                if (garbage.length > 8 && r.nextBoolean()) System.arraycopy(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'}, 0, garbage, 0, 8);
                feed(garbage, "garbage");
            }
        });
        assertEquals(5 * (CASES_PER_SOURCE + 1) + 100, images + errors);
        assertTrue(images >= 5, "the valid sources decode: " + images);
        assertTrue(errors > 100, "mutations are caught: " + errors);
    }
}
