package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.util.Arrays;
import java.util.Locale;
import java.util.SplittableRandom;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Test;

/**
 * The repetition measure ({@link SourceRepetition}) and the synthesis that keeps it low: the reuse penalty and the
 * guide's slack ({@link AnalogyParams#reuse()}, {@link AnalogyGuide#slack()}).
 */
class SourceRepetitionTest {
    /** A uniformly random source map may show this much overuse by chance (measured 1.2–1.3 below). */
    static final double CHANCE_OVERUSE = 1.6;
    /**
     * A flat target that the guide puts on one place of the example: with the slack and the reuse penalty its copies
     * must spread so that no 5 × 5 window carries more than this multiple of its fair share; the strict guide without
     * the penalty piles them up far above it.
     */
    static final double COLLAPSED_MAX_OVERUSE = 12;
    /** Any component of either bundled portrait's 256² painting on the standard face. */
    static final double FACE_MAX_OVERUSE = 10;

    @Test
    void onePatchTiledIsAllRepetitionAndUniformUseIsNot() {
        GrayU8 mask = ImageAnalogy.full(40, 40);
        int[] tiled = new int[4000];
        for (int i = 0; i < tiled.length; i++) tiled[i] = (10 + i % 5) + 40 * (20 + (i / 5) % 5);
        SourceRepetition t = SourceRepetition.of(tiled, mask, SourceRepetition.WINDOW);
        assertEquals(1.0, t.largestShare(), 1e-12, "every texel from one 5 × 5 window");
        assertEquals(1600 / 25.0, t.overuse(), 1e-9, "the window's use ÷ its fair share");
        SplittableRandom r = new SplittableRandom(3);
        int[] random = new int[40 * 40 * 20];
        for (int i = 0; i < random.length; i++) random[i] = r.nextInt(1600);
        SourceRepetition u = SourceRepetition.of(random, mask, SourceRepetition.WINDOW);
        System.out.printf(Locale.ROOT, "uniform random map: overuse %.3f%n", u.overuse());
        assertTrue(u.overuse() < CHANCE_OVERUSE, "uniform use: overuse " + u.overuse());
    }

    @Test
    void aCollapsedGuideSpreadsItsCopiesWithSlackAndReusePenalty() {
        InterleavedU8 ap = TestImages.texture(40, 40, 21);
        InterleavedU8 a = TestImages.blur(ap);
        InterleavedU8 b = flat(96, 96, a);
        GrayF32[] ca = AnalogyGuide.coordinates(40, 40);
        GrayF32 bx = new GrayF32(96, 96), by = new GrayF32(96, 96);
        Arrays.fill(bx.data, 20f);
        Arrays.fill(by.data, 20f);
        AnalogyParams strict = AnalogyParams.defaults().withReuse(0).withCandidates(1);
        double before = overuse(ImageAnalogy.synthesize(a, ap, b, null, null, new AnalogyGuide(ca[0], ca[1], bx, by, 24),
                strict, AnalogyMonitor.NONE));
        double after = overuse(ImageAnalogy.synthesize(a, ap, b, null, null,
                new AnalogyGuide(ca[0], ca[1], bx, by, 24, 10), AnalogyParams.defaults(), AnalogyMonitor.NONE));
        System.out.printf(Locale.ROOT, "collapsed guide: overuse %.2f strict, %.2f with slack and reuse penalty%n", before,
                after);
        assertTrue(after <= COLLAPSED_MAX_OVERUSE, "with slack and penalty: overuse " + after);
        assertTrue(before > COLLAPSED_MAX_OVERUSE, "the measure fails the strict guide: overuse " + before);
    }

    @Test
    void bundledPortraitsPaintingsDoNotTileOnePatch() throws IOException {
        assertFaceSpreads("astronaut", EmbeddedData.PHOTO_PNG, EmbeddedData.PHOTO_LANDMARKS);
        assertFaceSpreads("second portrait", "/org/facefit/landmarks/biden_whitehouse_pd.jpg",
                "/org/facefit/landmarks/biden_whitehouse_pd.mediapipe478.json");
    }

    private static void assertFaceSpreads(String name, String photoResource, String landmarkResource) throws IOException {
        InterleavedU8 photo;
        double[] landmarks;
        try (InputStream in = EmbeddedData.open(photoResource)) {
            photo = ImageFiles.read(in, photoResource);
        }
        try (InputStream in = EmbeddedData.open(landmarkResource)) {
            landmarks = LandmarkFile.read(in, landmarkResource);
        }
        FacePainting p = FacePainter.paint(photo, landmarks, EmbeddedData.genericHead(),
                PaintOptions.defaults().withTextureSize(256).withThreads(2), AnalogyMonitor.NONE);
        for (ComponentPainting c : p.components()) {
            SourceRepetition r = SourceRepetition.of(c.result().source(), p.photoMasks().widened(c.component()),
                    SourceRepetition.WINDOW);
            System.out.printf(Locale.ROOT, "%s %s: overuse %.2f, largest share %.4f%n", name, c.component().fileName(),
                    r.overuse(), r.largestShare());
            assertTrue(r.overuse() <= FACE_MAX_OVERUSE, name + " " + c.component().fileName() + ": overuse " + r.overuse());
        }
    }

    private static double overuse(AnalogyResult r) {
        return SourceRepetition.of(r.source(), ImageAnalogy.full(40, 40), SourceRepetition.WINDOW).overuse();
    }

    /** A w × h image of {@code like}'s mean colour. */
    private static InterleavedU8 flat(int w, int h, InterleavedU8 like) {
        long[] sum = new long[3];
        for (int y = 0; y < like.height; y++) {
            for (int x = 0; x < like.width; x++) for (int c = 0; c < 3; c++) sum[c] += like.getBand(x, y, c);
        }
        InterleavedU8 out = new InterleavedU8(w, h, 4);
        int n = like.width * like.height;
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                for (int c = 0; c < 3; c++) out.setBand(x, y, c, (int) (sum[c] / n));
                out.setBand(x, y, 3, 255);
            }
        }
        return out;
    }
}
