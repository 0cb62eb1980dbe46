package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import boofcv.struct.image.Planar;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.UnaryOperator;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The analogy learns a filter over the whole face (paper 001 §4, after Hertzmann et al. 2001 §4.1): the embedded portrait
 * painted onto the standard face gives the real portraits A (the photo's) and B (the face's in the paint layout) and the
 * ten components' masks in both; with A′ = filter(A), the per-component pipeline that {@link FacePainter} runs — one
 * masked analogy per component on its masks' boxes ({@link ComponentJob}), multi-band blended by the components' own
 * texels ({@link ComponentPainter#blend}), here without FacePainter's position guide ({@link AnalogyGuide}), so that
 * what is measured is the analogy learning the filter — must give a B′ close to filter(B) over the components' texels. A, A′, B, B′
 * and filter(B) side by side go to target/paint-test/face-filter-NAME.png (look there when a bound fails).
 */
class FaceFilterLearningTest {
    static final int SIZE = 256;
    /**
     * PSNR(B′, filter(B)) over the components' own texels must reach these (measured 27.4, 27.3 and 18.9 dB at the
     * defaults, seed 1, 256²: docs/paint.md); A and B are two different faces' portraits, A with the photo's skin detail,
     * so the bounds sit below the same-image ones of {@link ImageAnalogyTest}.
     */
    static final double BLUR_MIN_PSNR_DB = 25.0, COLOUR_MIN_PSNR_DB = 24.0, EMBOSS_MIN_PSNR_DB = 16.0;
    /**
     * … and B′ must be closer to filter(B) than to B by at least this (the filter learnt, not B copied back; measured 3.2,
     * 11.1 and 7.3 dB).
     */
    static final double MIN_GAIN_DB = 2.0;
    static final Path OUT = Path.of("target", "paint-test");

    static FacePainting painting;
    static GrayU8 faceTexels;

    @BeforeAll
    static void paintOnce() throws IOException {
        InterleavedU8 photo;
        double[] landmarks;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, "astronaut");
        }
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            landmarks = LandmarkFile.read(in, "astronaut landmarks");
        }
        painting = FacePainter.paint(photo, landmarks, EmbeddedData.genericHead(),
                PaintOptions.defaults().withTextureSize(SIZE).withThreads(2), AnalogyMonitor.NONE);
        ComponentMasks m = painting.textureMasks();
        faceTexels = new GrayU8(m.width(), m.height());
        for (FaceComponent c : FaceComponent.values()) {
            GrayU8 own = m.own(c);
            for (int i = 0; i < own.data.length; i++) if (own.data[i] != 0) faceTexels.data[i] = 1;
        }
    }

    @Test
    void blurOfTheWholeFaceIsLearnt() throws IOException {
        learns("blur", TestImages::blur, BLUR_MIN_PSNR_DB);
    }

    @Test
    void colourShiftOfTheWholeFaceIsLearnt() throws IOException {
        learns("colour", TestImages::colourShift, COLOUR_MIN_PSNR_DB);
    }

    @Test
    void embossOfTheWholeFaceIsLearnt() throws IOException {
        learns("emboss", TestImages::emboss, EMBOSS_MIN_PSNR_DB);
    }

    private void learns(String name, UnaryOperator<InterleavedU8> filter, double minPsnr) throws IOException {
        InterleavedU8 a = painting.photoPortrait(), b = painting.texturePortrait();
        InterleavedU8 ap = filter.apply(a), expected = filter.apply(b);
        InterleavedU8 bp = paintComponents(a, filter, b);
        double psnr = psnr(bp, expected, faceTexels), baseline = psnr(b, expected, faceTexels), toB = psnr(bp, b, faceTexels);
        System.out.printf(Locale.ROOT, "face %s: PSNR(B', f(B)) %.2f dB, PSNR(B', B) %.2f dB, PSNR(B, f(B)) %.2f dB over %d texels%n",
                name, psnr, toB, baseline, count(faceTexels));
        Path picture = OUT.resolve("face-filter-" + name + ".png");
        Files.createDirectories(OUT);
        ImageFiles.writePng(ImageAnalogyTest.side(a, ap, b, bp, expected), picture);
        assertTrue(psnr >= minPsnr, name + ": PSNR " + psnr + " dB below " + minPsnr + "; see " + picture);
        assertTrue(psnr >= toB + MIN_GAIN_DB, name + ": B′ is " + psnr + " dB from filter(B) but " + toB + " dB from B: the filter was"
                + " not learnt; see " + picture);
    }

    /**
     * The ten components' analogies A : A′ :: B : B′ on the painting's masks, blended as {@link FacePainter} blends. Per
     * component A is first remapped to B's luminance mean and SD over the component's masks and A′ is the filter of that
     * (Hertzmann et al. §3.4 remap A and A′ alike): the analogy's own remapping only steers the search, and B′ copies
     * A′'s colours as they are (the photo as palette), so without it B′ would carry the photo's brightness, not B's.
     */
    static InterleavedU8 paintComponents(InterleavedU8 a, UnaryOperator<InterleavedU8> filter, InterleavedU8 b) {
        ComponentMasks src = painting.photoMasks(), tgt = painting.textureMasks();
        List<AnalogyResult> results = new ArrayList<>();
        List<GrayU8> own = new ArrayList<>();
        for (FaceComponent c : FaceComponent.values()) {
            if (tgt.count(c) == 0) continue;
            InterleavedU8 ac = remapped(a, src.widened(c), b, tgt.widened(c));
            ComponentPainting p = ComponentJob.paint(c, ac, filter.apply(ac), b, src.widened(c), tgt.widened(c),
                    AnalogyParams.defaults(), AnalogyMonitor.NONE);
            results.add(p.result());
            own.add(tgt.own(c));
        }
        assertEquals(FaceComponent.values().length, results.size(), "every component is on the texture");
        return ComponentPainter.blend(results, own, FacePainter.blendLevels(tgt.margin()));
    }

    /** {@code a} with its luminance mapped linearly to B's mean and SD (over the masks), all three channels alike. */
    static InterleavedU8 remapped(InterleavedU8 a, GrayU8 aMask, InterleavedU8 b, GrayU8 bMask) {
        Planar<GrayF32> rgb = ColourPlanes.rgb(a);
        GrayF32 ya = ColourPlanes.luminance(rgb), yb = ColourPlanes.luminance(ColourPlanes.rgb(b));
        LuminanceRemap.remap(ya, aMask, yb, bMask, rgb.getBand(0), rgb.getBand(1), rgb.getBand(2));
        return ColourPlanes.toRgba(rgb);
    }

    /** PSNR over RGB where {@code mask} is set, in dB. */
    static double psnr(InterleavedU8 x, InterleavedU8 y, GrayU8 mask) {
        double sum = 0;
        long n = 0;
        for (int j = 0; j < x.height; j++) {
            for (int i = 0; i < x.width; i++) {
                if (mask.get(i, j) == 0) continue;
                for (int c = 0; c < 3; c++) {
                    double d = x.getBand(i, j, c) - y.getBand(i, j, c);
                    sum += d * d;
                    n++;
                }
            }
        }
        return 10 * Math.log10(255.0 * 255.0 / Math.max(sum / n, 1e-12));
    }

    static int count(GrayU8 m) {
        int n = 0;
        for (byte v : m.data) if (v != 0) n++;
        return n;
    }
}
