package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.util.ArrayList;
import java.util.List;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The fill with the segmentation on the synthetic portrait of {@link HeadSegmentationTest}, measured against
 * its known truth: a flat grid mesh over the head's region of the photo (UV = photo position), its triangles
 * inside the face ellipse the face region, everything above the cut. Used texels that still show the photo's
 * background must stay at most {@link #MAX_BACKGROUND_TEXELS}, by the truth and by the independent check that
 * metrics.json reports ({@link RestOfHeadFill.Result#backgroundTexelFraction()}, which before the fill is large);
 * hair texels must stay the photo's.
 */
class RestOfHeadFillSegmentationTest {
    /** The bound on used background texels. */
    static final double MAX_BACKGROUND_TEXELS = 0.005;
    /**
     * At most this fraction of the used hair texels may stop showing hair: a texel whose colour after the fill is
     * farther than the portrait's noise ({@link HeadSegmentationTest#NOISE}) from the hair's colour in any channel.
     * Hair along the outline may be replaced, by copies of hair.
     */
    static final double MAX_HAIR_REPLACED = 0.02;
    static final int GRID = 41;
    /** The head's region of the synthetic portrait shows at least this much background before the fill. */
    static final double MIN_RAW_BACKGROUND = 0.1;

    @ParameterizedTest
    @ValueSource(strings = {"plain", "mirror", "half", "recolour", "moved"})
    void usedTexelsShowNoBackgroundAndKeepTheHair(String variant) {
        HeadSegmentationTest.Portrait p = switch (variant) {
            case "mirror" -> HeadSegmentationTest.portrait(1, 0, 0, true, false);
            case "half" -> HeadSegmentationTest.portrait(0.5, 0, 0, false, false);
            case "recolour" -> HeadSegmentationTest.portrait(1, 0, 0, false, true);
            case "moved" -> HeadSegmentationTest.portrait(1, 70, 20, false, false);
            default -> HeadSegmentationTest.portrait(1, 0, 0, false, false);
        };
        // the head's region: 1.8 face radii sideways, from 2.3 above the face centre to the chin
        double x0 = p.cx() - 1.8 * p.a(), x1 = p.cx() + 1.8 * p.a(), y0 = p.cy() - 2.3 * p.b(), y1 = p.cy() + p.b();
        double[] pos = new double[3 * GRID * GRID], uv = new double[2 * GRID * GRID];
        for (int j = 0; j < GRID; j++) {
            for (int i = 0; i < GRID; i++) {
                int v = j * GRID + i;
                double px = x0 + (x1 - x0) * i / (GRID - 1), py = y0 + (y1 - y0) * j / (GRID - 1);
                pos[3 * v] = px;
                pos[3 * v + 1] = -py;
                uv[2 * v] = px / p.w();
                uv[2 * v + 1] = 1 - py / p.h();
            }
        }
        int[] t = new int[6 * (GRID - 1) * (GRID - 1)];
        List<Integer> face = new ArrayList<>();
        int k = 0;
        for (int j = 0; j + 1 < GRID; j++) {
            for (int i = 0; i + 1 < GRID; i++) {
                int a = j * GRID + i, b = a + 1, c = a + GRID + 1, d = a + GRID;
                int[][] tris = {{a, c, b}, {a, d, c}};
                for (int[] tri : tris) {
                    double mx = 0, my = 0;
                    for (int q : tri) { mx += pos[3 * q]; my -= pos[3 * q + 1]; }
                    mx /= 3; my /= 3;
                    double fx = (mx - p.cx()) / p.a(), fy = (my - p.cy()) / p.b();
                    if (fx * fx + fy * fy < 0.8) face.add(k / 3);
                    for (int q : tri) t[k++] = q;
                }
            }
        }
        Mesh mesh = Mesh.of(pos, t);
        int[] faceIds = face.stream().mapToInt(Integer::intValue).toArray();
        InterleavedU8 photo = Rgba.fromArgb(p.w(), p.h(), p.argb());
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, mesh, uv, faceIds, Double.NEGATIVE_INFINITY,
                RestOfHeadFill.Config.DEFAULT);
        boolean[] used = new boolean[p.w() * p.h()];
        for (int f = 0; f < mesh.triangleCount(); f++) {
            UvRaster.triangle(uv, t, f, p.w(), p.h(), (x, y, b0, b1, b2) -> used[y * p.w() + x] = true);
        }
        int n = 0, bgShown = 0, hair = 0, hairReplaced = 0;
        for (int i = 0; i < used.length; i++) {
            if (!used[i]) continue;
            n++;
            boolean same = Rgba.get(r.texture(), i % p.w(), i / p.w()) == p.argb()[i];
            if (p.truth()[i] == HeadSegmentationTest.BACKGROUND && same) bgShown++;
            if (p.truth()[i] == HeadSegmentationTest.HAIR) {
                hair++;
                if (!showsHair(Rgba.get(r.texture(), i % p.w(), i / p.w()))) hairReplaced++;
            }
        }
        double bgFraction = bgShown / (double) n, hairFraction = hairReplaced / (double) Math.max(1, hair);
        // the metric of metrics.json: the independent check's background in the used texels' colours
        boolean[] faceCovered = new boolean[used.length];
        for (int f : faceIds) UvRaster.triangle(uv, t, f, p.w(), p.h(), (x, y, b0, b1, b2) -> faceCovered[y * p.w() + x] = true);
        boolean[] checkBg = BackgroundCheck.classify(p.argb(), p.w(), p.h(), faceCovered);
        int rawBg = 0;
        for (int i = 0; i < used.length; i++) if (used[i] && checkBg[i]) rawBg++;
        double raw = rawBg / (double) n;
        assertTrue(raw > MIN_RAW_BACKGROUND, variant + ": the photo as it is puts background on " + raw + " of the used texels");
        assertTrue(r.backgroundTexelFraction() <= MAX_BACKGROUND_TEXELS, variant + ": backgroundTexelFraction after the fill "
                + r.backgroundTexelFraction() + " (the photo as it is: " + raw + ")");
        System.out.printf("fill %s: used %d, background shown %.4f, hair lost %.4f, backgroundTexelFraction %.4f (raw %.4f)%n",
                variant, n, bgFraction, hairFraction, r.backgroundTexelFraction(), raw);
        assertTrue(hair > 100, "the head's region holds hair: " + hair);
        assertTrue(bgFraction <= MAX_BACKGROUND_TEXELS, variant + ": used texels showing background " + bgFraction);
        assertTrue(hairFraction <= MAX_HAIR_REPLACED, variant + ": hair texels no longer showing hair " + hairFraction);
    }

    /** Within the noise of the synthetic portrait's hair colour in every channel. */
    static boolean showsHair(int argb) {
        int[] hair = HeadSegmentationTest.HAIR_RGB;
        for (int c = 0; c < 3; c++) {
            if (Math.abs(((argb >> (16 - 8 * c)) & 255) - hair[c]) > HeadSegmentationTest.NOISE) return false;
        }
        return true;
    }
}
