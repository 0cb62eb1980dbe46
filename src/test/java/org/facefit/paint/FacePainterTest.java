package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayU8;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * {@link FacePainter} on the embedded portrait and the standard face, at a 256-texel texture (the 512 run is timed
 * in docs/benchmarks/paint.md): components keep to their own part of the photo, the seams stay smooth, a seed
 * repeats the texture whatever the thread count, progress comes within a second, bad input gives one line.
 */
class FacePainterTest {
    static final int SIZE = 256;
    /**
     * Mean |gradient| across the seams between components over the mean |gradient| inside them must stay below
     * this (measured 1.47 at 256², docs/paint.md): a seam may be twice as busy as the skin, not more.
     */
    static final double MAX_SEAM_RATIO = 2.5;
    /** The blend must remove at least this share of the hard cut's seam ratio (each texel from its own layer). */
    static final double MIN_SEAM_REDUCTION = 0.5;
    /** The monitor must hear from the painter at least this often (ms). */
    static final long MAX_REPORT_GAP_MS = 1000;

    static InterleavedU8 photo;
    static double[] landmarks;
    static Mesh face;
    static FacePainting painting;
    static long maxGapMs;
    static List<long[]> reports = new ArrayList<>();

    @BeforeAll
    static void paintOnce() throws IOException {
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, "astronaut");
        }
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            landmarks = LandmarkFile.read(in, "astronaut landmarks");
        }
        face = EmbeddedData.genericHead();
        long[] last = {System.nanoTime()};
        painting = FacePainter.paint(photo, landmarks, face, options(2), new AnalogyMonitor() {
            @Override
            public void progress(long done, long total) {
                long now = System.nanoTime();
                maxGapMs = Math.max(maxGapMs, (now - last[0]) / 1_000_000);
                last[0] = now;
                reports.add(new long[] {done, total});
            }

            @Override
            public boolean cancelled() {
                return false;
            }
        });
        Path out = Path.of("target/paint-test");
        Files.createDirectories(out);
        ImageFiles.writePng(painting.texture(), out.resolve("face-texture.png"));
    }

    static PaintOptions options(int threads) {
        return PaintOptions.defaults().withTextureSize(SIZE).withThreads(threads);
    }

    @Test
    void everyComponentIsPaintedAndTheTextureIsOpaque() {
        assertEquals(FaceComponent.values().length, painting.components().size());
        assertTrue(Rgba.isOpaque(painting.texture()));
        assertEquals(SIZE, painting.texture().width);
        assertTrue(painting.mesh().hasTexCoords());
    }

    @Test
    void eachComponentCopiesOnlyFromItsOwnPartOfThePhoto() {
        for (ComponentPainting c : painting.components()) {
            GrayU8 allowed = painting.photoMasks().widened(c.component());
            int copied = 0;
            for (int s : c.result().source()) {
                if (s < 0) continue;
                copied++;
                assertTrue(allowed.data[s] != 0, c.component() + " copies photo pixel " + s + " outside its component");
            }
            assertTrue(copied > 0, c.component() + " copied nothing");
            assertEquals(c.targetPixels(), copied, c.component() + ": every target texel has a source");
        }
    }

    @Test
    void seamsBetweenComponentsAreSmooth() {
        ComponentMasks m = painting.textureMasks();
        double blended = seamRatio(painting.texture(), m);
        InterleavedU8 hard = Rgba.create(SIZE, SIZE);
        for (ComponentPainting c : painting.components()) {
            GrayU8 own = m.own(c.component());
            for (int y = 0; y < SIZE; y++) {
                for (int x = 0; x < SIZE; x++) {
                    if (own.get(x, y) != 0) Rgba.set(hard, x, y, Rgba.get(c.result().image(), x, y));
                }
            }
        }
        double cut = seamRatio(hard, m);
        System.out.printf("seam ratio blended %.3f, hard cut %.3f%n", blended, cut);
        assertTrue(blended < MAX_SEAM_RATIO, "seam ratio " + blended);
        assertTrue(blended < (1 - MIN_SEAM_REDUCTION) * cut, "blended " + blended + " vs the hard cut's " + cut);
    }

    /** Mean luminance step between 4-neighbours of different components over that between neighbours of one. */
    static double seamRatio(InterleavedU8 img, ComponentMasks m) {
        double seam = 0, inside = 0;
        long ns = 0, ni = 0;
        for (int y = 0; y < SIZE - 1; y++) {
            for (int x = 0; x < SIZE - 1; x++) {
                int l = m.label(x, y);
                if (l < 0) continue;
                for (int[] d : new int[][] {{1, 0}, {0, 1}}) {
                    int l2 = m.label(x + d[0], y + d[1]);
                    if (l2 < 0) continue;
                    double g = Math.abs(luma(img, x, y) - luma(img, x + d[0], y + d[1]));
                    if (l2 == l) {
                        inside += g;
                        ni++;
                    } else {
                        seam += g;
                        ns++;
                    }
                }
            }
        }
        return (seam / ns) / (inside / ni);
    }

    static double luma(InterleavedU8 img, int x, int y) {
        int c = Rgba.get(img, x, y);
        return 0.299 * (c >> 16 & 0xFF) + 0.587 * (c >> 8 & 0xFF) + 0.114 * (c & 0xFF);
    }

    @Test
    void aSeedRepeatsTheTextureWhateverTheThreads() {
        FacePainting again = FacePainter.paint(photo, landmarks, face, options(1), AnalogyMonitor.NONE);
        assertArrayEquals(painting.texture().data, again.texture().data);
        for (int k = 0; k < painting.components().size(); k++) {
            assertArrayEquals(painting.components().get(k).result().source(), again.components().get(k).result().source());
        }
    }

    @Test
    void progressComesWithinASecondAndEndsComplete() {
        assertTrue(maxGapMs <= MAX_REPORT_GAP_MS, "largest gap between reports " + maxGapMs + " ms");
        long[] lastReport = reports.get(reports.size() - 1);
        assertEquals(lastReport[1], lastReport[0]);
    }

    @Test
    void cancellingStopsThePainting() {
        int[] calls = {0};
        assertThrows(AnalogyCancelledException.class, () -> FacePainter.paint(photo, landmarks, face, options(2),
                new AnalogyMonitor() {
                    @Override
                    public void progress(long done, long total) {
                        calls[0]++;
                    }

                    @Override
                    public boolean cancelled() {
                        return calls[0] >= 3;
                    }
                }));
    }

    @Test
    void badInputGivesOneLine() {
        oneLine("photo: no landmarks", () -> FacePainter.paint(photo, (double[]) null, face, options(1), AnalogyMonitor.NONE));
        InterleavedU8 tiny = Rgba.create(16, 16);
        oneLine("smaller than 32×32", () -> FacePainter.paint(tiny, landmarks, face, options(1), AnalogyMonitor.NONE));
        InterleavedU8 huge = new InterleavedU8();
        huge.width = 10_000;
        huge.height = 10_000;
        huge.numBands = 4;
        oneLine("is more than", () -> FacePainter.paint(huge, landmarks, face, options(1), AnalogyMonitor.NONE));
        double[] shifted = landmarks.clone();
        for (int i = 0; i < shifted.length; i += 3) shifted[i] += 2000;
        oneLine("lies outside", () -> FacePainter.paint(photo, shifted, face, options(1), AnalogyMonitor.NONE));
        double[] small = landmarks.clone();
        for (int i = 0; i < small.length; i++) small[i] *= 0.05;
        oneLine("too small", () -> FacePainter.paint(photo, small, face, options(1), AnalogyMonitor.NONE));
        oneLine("need 478", () -> FacePainter.paint(photo, new double[30], face, options(1), AnalogyMonitor.NONE));
        Mesh triangle = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2});
        oneLine("not the reference topology", () -> FacePainter.paint(photo, landmarks, triangle, options(1),
                AnalogyMonitor.NONE));
        oneLine("texture size 20", () -> options(1).withTextureSize(20));
    }

    @Test
    void aPhotoWithoutAFaceGivesOneLine() {
        InterleavedU8 grey = Rgba.create(256, 256);
        for (int y = 0; y < 256; y++) for (int x = 0; x < 256; x++) Rgba.setRgb(grey, x, y, 128, 128, 128);
        PhotoLandmarker detector = new PhotoLandmarker(FaceModels.load());
        oneLine("photo: no face found", () -> FacePainter.paint(grey, detector, face, options(1), AnalogyMonitor.NONE));
    }

    static void oneLine(String expected, org.junit.jupiter.api.function.Executable call) {
        PaintInputException e = assertThrows(PaintInputException.class, call);
        assertTrue(e.getMessage().contains(expected), "'" + e.getMessage() + "' lacks '" + expected + "'");
        assertFalse(e.getMessage().contains("\n"), "more than one line: " + e.getMessage());
    }
}
