package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.UnaryOperator;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Test;

/** The analogy learns known filters from generated images (Hertzmann et al. 2001, §4.1 "traditional filters"). */
class ImageAnalogyTest {
    /** B′ must reach these PSNRs against filter(B) (measured 30.1, 26.6 and 19.1 dB at the defaults). */
    static final double BLUR_MIN_PSNR_DB = 28.0;
    static final double COLOUR_MIN_PSNR_DB = 25.0;
    static final double EMBOSS_MIN_PSNR_DB = 17.0;
    /** … and beat the do-nothing answer, B itself, by this much. */
    static final double MIN_GAIN_DB = 3.0;
    static final int SIZE = 64;
    static final Path OUT = Path.of("target", "paint-test");

    @Test
    void learnsBlur() throws IOException {
        learns("blur", TestImages::blur, BLUR_MIN_PSNR_DB);
    }

    @Test
    void learnsColourShift() throws IOException {
        learns("colour", TestImages::colourShift, COLOUR_MIN_PSNR_DB);
    }

    @Test
    void learnsEmboss() throws IOException {
        learns("emboss", TestImages::emboss, EMBOSS_MIN_PSNR_DB);
    }

    private void learns(String name, UnaryOperator<InterleavedU8> filter, double minPsnr) throws IOException {
        InterleavedU8 a = TestImages.half(SIZE, SIZE, 11, false);
        InterleavedU8 b = TestImages.half(SIZE, SIZE, 11, true);
        InterleavedU8 ap = filter.apply(a);
        InterleavedU8 expected = filter.apply(b);
        AnalogyResult r = ImageAnalogy.synthesize(a, ap, b, null, null, AnalogyParams.defaults(), AnalogyMonitor.NONE);
        double psnr = TestImages.psnr(r.image(), expected);
        double baseline = TestImages.psnr(b, expected);
        Files.createDirectories(OUT);
        ImageFiles.writePng(side(a, ap, b, r.image(), expected), OUT.resolve(name + ".png"));
        System.out.printf("%s: PSNR %.2f dB (B itself %.2f dB), coherent %.2f%n", name, psnr, baseline,
                r.coherentFraction());
        assertTrue(psnr >= minPsnr, name + ": PSNR " + psnr + " dB below " + minPsnr + "; see " + OUT);
        assertTrue(psnr >= baseline + MIN_GAIN_DB, name + ": PSNR " + psnr + " vs unfiltered " + baseline);
    }

    @Test
    void sameSeedSameOutput() {
        InterleavedU8 a = TestImages.texture(40, 40, 5);
        InterleavedU8 b = TestImages.texture(40, 40, 6);
        InterleavedU8 ap = TestImages.blur(a);
        AnalogyParams p = AnalogyParams.defaults().withSeed(7);
        AnalogyResult r1 = ImageAnalogy.synthesize(a, ap, b, null, null, p, AnalogyMonitor.NONE);
        AnalogyResult r2 = ImageAnalogy.synthesize(a, ap, b, null, null, p, AnalogyMonitor.NONE);
        assertArrayEquals(r1.image().data, r2.image().data);
        assertArrayEquals(r1.source(), r2.source());
    }

    @Test
    void sourceMaskIsRespected() {
        InterleavedU8 a = TestImages.texture(48, 48, 5);
        InterleavedU8 b = TestImages.texture(48, 48, 6);
        GrayU8 left = new GrayU8(48, 48);
        for (int y = 0; y < 48; y++) for (int x = 0; x < 20; x++) left.set(x, y, 1);
        GrayU8 disc = new GrayU8(48, 48);
        for (int y = 0; y < 48; y++) for (int x = 0; x < 48; x++) if ((x - 24) * (x - 24) + (y - 24) * (y - 24) < 300) disc.set(x, y, 1);
        AnalogyResult r = ImageAnalogy.synthesize(a, TestImages.blur(a), b, left, disc, AnalogyParams.defaults(),
                AnalogyMonitor.NONE);
        for (int i = 0; i < r.source().length; i++) {
            int s = r.source()[i];
            boolean inTarget = disc.data[i] != 0;
            assertEquals(inTarget, s >= 0, "pixel " + i + " synthesised iff in the target mask");
            if (s >= 0) assertTrue(s % 48 < 20, "pixel " + i + " copies A pixel " + s + " outside the source mask");
        }
    }

    @Test
    void progressReportedAndCancellationStops() {
        InterleavedU8 a = TestImages.texture(64, 64, 5);
        InterleavedU8 b = TestImages.texture(64, 64, 6);
        long[] calls = new long[2];
        AnalogyMonitor cancelAfterTwo = new AnalogyMonitor() {
            @Override
            public void progress(long done, long total) {
                calls[0]++;
                calls[1] = total;
            }

            @Override
            public boolean cancelled() {
                return calls[0] >= 2;
            }
        };
        assertThrows(AnalogyCancelledException.class, () -> ImageAnalogy.synthesize(a, a, b, null, null,
                AnalogyParams.defaults(), cancelAfterTwo));
        assertEquals(2, calls[0]);
        assertTrue(calls[1] > 64 * 64, "total counts all levels: " + calls[1]);
    }

    @Test
    void badInputOneClearLine() {
        InterleavedU8 a = TestImages.texture(32, 32, 1);
        InterleavedU8 tiny = TestImages.texture(4, 40, 1);
        InterleavedU8 other = TestImages.texture(33, 32, 1);
        InterleavedU8 huge = new InterleavedU8(2048, 1024, 4);
        line("target B is 4×40, smaller than 8×8", () -> run(a, a, tiny));
        line("example A′ is 33×32 but A is 32×32: they must be the same size", () -> run(a, other, a));
        line("example A is 2048×1024, more than 1048576 pixels", () -> run(huge, huge, a));
        GrayU8 empty = new GrayU8(32, 32);
        AnalogyInputException e = assertThrows(AnalogyInputException.class, () -> ImageAnalogy.synthesize(a, a, a,
                empty, null, AnalogyParams.defaults(), AnalogyMonitor.NONE));
        assertEquals("source mask is empty", e.getMessage());
    }

    private static void line(String expected, Runnable r) {
        AnalogyInputException e = assertThrows(AnalogyInputException.class, r::run);
        assertEquals(expected, e.getMessage());
    }

    private static void run(InterleavedU8 a, InterleavedU8 ap, InterleavedU8 b) {
        ImageAnalogy.synthesize(a, ap, b, null, null, AnalogyParams.defaults(), AnalogyMonitor.NONE);
    }

    /** The images side by side, for a look. */
    static InterleavedU8 side(InterleavedU8... imgs) {
        int w = 0;
        int h = 0;
        for (InterleavedU8 i : imgs) {
            w += i.width + 2;
            h = Math.max(h, i.height);
        }
        InterleavedU8 out = new InterleavedU8(w, h, 4);
        int x0 = 0;
        for (InterleavedU8 i : imgs) {
            for (int y = 0; y < i.height; y++) {
                for (int x = 0; x < i.width; x++) {
                    for (int c = 0; c < 3; c++) out.setBand(x0 + x, y, c, (byte) i.getBand(x, y, c));
                    out.setBand(x0 + x, y, 3, (byte) 255);
                }
            }
            x0 += i.width + 2;
        }
        return out;
    }
}
