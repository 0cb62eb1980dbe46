package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

/**
 * The segmentation on a synthetic portrait whose truth is known: a skin face, light grey hair above it, a
 * background of gold and blue curtain stripes with a cream wall band at the top (lighter than the hair, of
 * nearly its colour), a neck and a dark suit; and on variants of it (mirrored, rescaled, cropped,
 * recoloured, moved).
 */
class HeadSegmentationTest {
    /** At most this fraction of the hair may be called background. */
    static final double MAX_HAIR_LOST = 0.10;
    /** At most this fraction of the background around the head (above the chin) may be called person. */
    static final double MAX_BACKGROUND_KEPT = 0.02;
    static final int NOISE = 8;
    /** The hair's colour (before noise). */
    static final int[] HAIR_RGB = {190, 190, 195};

    /** Truth labels. */
    static final int FACE = 1, HAIR = 2, BACKGROUND = 3, BODY = 4;

    record Portrait(int[] argb, int[] truth, int w, int h, double cx, double cy, double a, double b) {
        boolean[] face() {
            boolean[] f = new boolean[w * h];
            for (int i = 0; i < f.length; i++) f[i] = truth[i] == FACE;
            return f;
        }
    }

    /** The portrait at scale {@code s}, face centre shifted by (dx, dy), mirrored, background colours swapped. */
    static Portrait portrait(double s, int dx, int dy, boolean mirror, boolean recolour) {
        int w = (int) Math.round(400 * s), h = (int) Math.round(500 * s);
        double cx = 200 * s + dx, cy = 260 * s + dy, a = 60 * s, b = 80 * s;
        int[] gold = recolour ? new int[] {150, 60, 150} : new int[] {200, 160, 60};
        int[] blue = recolour ? new int[] {60, 140, 70} : new int[] {40, 70, 130};
        int[] argb = new int[w * h], truth = new int[w * h];
        Random r = new Random(11);
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                double xx = mirror ? w - 1 - x : x;
                double fx = (xx + 0.5 - cx) / a, fy = (y + 0.5 - cy) / b;
                double hx = (xx + 0.5 - cx) / (1.4 * a), hy = (y + 0.5 - (cy - 0.35 * b)) / (1.5 * b);
                int[] c;
                int t;
                if (fx * fx + fy * fy <= 1) { c = new int[] {205, 150, 125}; t = FACE; }
                else if (hx * hx + hy * hy <= 1 && y < cy) { c = HAIR_RGB; t = HAIR; }
                else if (Math.abs(xx + 0.5 - cx) < 0.6 * a && y > cy) { c = new int[] {170, 115, 95}; t = BODY; }
                else if (y > cy + 2 * b) { c = new int[] {30, 30, 35}; t = BODY; }
                else if (y < cy - 2.6 * b) { c = new int[] {238, 230, 212}; t = BACKGROUND; }
                else { c = ((int) Math.floor((xx + 0.5) / (40 * s))) % 2 == 0 ? gold : blue; t = BACKGROUND; }
                int i = y * w + x;
                truth[i] = t;
                argb[i] = 0xFF000000 | ch(c[0], r) << 16 | ch(c[1], r) << 8 | ch(c[2], r);
            }
        }
        return new Portrait(argb, truth, w, h, mirror ? w - cx : cx, cy, a, b);
    }

    static int ch(int v, Random r) {
        return Math.max(0, Math.min(255, v + r.nextInt(2 * NOISE + 1) - NOISE));
    }

    /** {hair lost, background kept} over the region within 2.2 face radii sideways, from 2.4 radii above to the chin. */
    static double[] errors(Portrait p, HeadSegmentation.Result r) {
        int hair = 0, lost = 0, bg = 0, kept = 0;
        for (int y = 0; y < p.h; y++) {
            for (int x = 0; x < p.w; x++) {
                if (Math.abs(x + 0.5 - p.cx) > 2.2 * p.a || y + 0.5 < p.cy - 2.4 * p.b || y + 0.5 > p.cy + p.b) continue;
                int i = y * p.w + x;
                if (p.truth[i] == HAIR) { hair++; if (r.background()[i]) lost++; }
                if (p.truth[i] == BACKGROUND) { bg++; if (!r.background()[i]) kept++; }
            }
        }
        assertTrue(hair > 100 && bg > 100, "the portrait has hair (" + hair + ") and background (" + bg + ")");
        return new double[] {lost / (double) hair, kept / (double) bg};
    }

    @ParameterizedTest
    @ValueSource(strings = {"plain", "mirror", "half", "double", "crop", "recolour", "moved"})
    void hairIsPersonAndCurtainsAndWallAreBackground(String variant) {
        Portrait p = switch (variant) {
            case "mirror" -> portrait(1, 0, 0, true, false);
            case "half" -> portrait(0.5, 0, 0, false, false);
            case "double" -> portrait(2, 0, 0, false, false);
            case "crop" -> portrait(1, 0, -60, false, false);
            case "recolour" -> portrait(1, 0, 0, false, true);
            case "moved" -> portrait(1, 70, 20, false, false);
            default -> portrait(1, 0, 0, false, false);
        };
        HeadSegmentation.Result r = HeadSegmentation.segment(p.argb, p.w, p.h, p.face());
        double[] e = errors(p, r);
        System.out.printf("segmentation %s: hair lost %.4f, background kept %.4f, %.0f ms%n", variant, e[0], e[1], r.millis());
        assertTrue(e[0] <= MAX_HAIR_LOST, variant + ": hair called background " + e[0]);
        assertTrue(e[1] <= MAX_BACKGROUND_KEPT, variant + ": background called person " + e[1]);
    }

    /** A photo smaller than {@link HeadSegmentation#REGIONS} pixels (a thumbnail, a tiny embedded texture) still segments. */
    @Test
    void aPhotoWithFewerPixelsThanSuperpixelsSegments() {
        int w = 30, h = 20;
        int[] argb = new int[w * h];
        boolean[] face = new boolean[w * h];
        for (int y = 0; y < h; y++) {
            for (int x = 0; x < w; x++) {
                boolean in = x >= 10 && x < 20 && y >= 5 && y < 15;
                face[y * w + x] = in;
                argb[y * w + x] = in ? 0xffd09070 : 0xff3050a0 + ((x + y) % 2) * 0x101010;
            }
        }
        HeadSegmentation.Result r = HeadSegmentation.segment(argb, w, h, face);
        for (int i = 0; i < w * h; i++) if (face[i]) assertTrue(!r.background()[i], "face pixel " + i + " called background");
        assertTrue(r.superpixels() <= w * h / HeadSegmentation.MIN_REGION_PIXELS, "superpixels " + r.superpixels());
    }

    @Test
    void faceIsNeverBackgroundAndNoFaceMeansNoBackground() {
        Portrait p = portrait(1, 0, 0, false, false);
        boolean[] face = p.face();
        HeadSegmentation.Result r = HeadSegmentation.segment(p.argb, p.w, p.h, face);
        for (int i = 0; i < face.length; i++) if (face[i]) assertTrue(!r.background()[i], "face pixel " + i);
        assertEquals(0, HeadSegmentation.segment(p.argb, p.w, p.h, new boolean[face.length]).count());
    }
}
