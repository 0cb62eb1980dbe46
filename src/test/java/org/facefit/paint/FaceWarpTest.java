package org.facefit.paint;

import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.GrayF32;
import boofcv.struct.image.GrayU8;
import java.io.IOException;
import java.io.InputStream;
import org.facefit.data.EmbeddedData;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The texture-to-photo warp of the face painting ({@link FaceWarp}) and the guide's mirror fold
 * ({@link AnalogyGuide#foldedInto}): the reference curves land on the photo's curves, left on left; a mirrored photo
 * moves every warped texel to the mirror image of its place; folded positions lie in the source mask.
 */
class FaceWarpTest {
    static final int SIZE = 256;
    /** Warped curve centroid to the photo's, in outer-eye distances. */
    static final double CURVE_TOLERANCE = 0.05;
    /** Mirrored photo: warped positions against the mirror images of the original ones, in outer-eye distances. */
    static final double MIRROR_TOLERANCE = 0.02;

    static ReferenceModel ref;
    static TextureLayout layout;
    static double[] xy;
    static double eye;

    @BeforeAll
    static void load() throws IOException {
        ref = ReferenceModel.embedded();
        PaintLayout pl = PaintLayout.of(ref, TextureComponents.vertexLabels(ref));
        layout = TextureLayout.of(pl.unclamped(ref.mesh()), SIZE, SIZE);
        double[] xyz;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_LANDMARKS)) {
            xyz = LandmarkFile.read(in, "astronaut landmarks");
        }
        xy = new double[2 * (xyz.length / 3)];
        for (int i = 0; i < xyz.length / 3; i++) {
            xy[2 * i] = xyz[3 * i];
            xy[2 * i + 1] = xyz[3 * i + 1];
        }
        eye = Math.hypot(xy[2 * 263] - xy[2 * 33], xy[2 * 263 + 1] - xy[2 * 33 + 1]);
    }

    @Test
    void curvesLandOnThePhotosCurvesLeftOnLeft() {
        float[] warp = FaceWarp.of(layout, ref, xy);
        MediaPipeRegions mp = MediaPipeRegions.embedded();
        check(warp, ContourCurve.LEFT_EYE, PhotoPortrait.points(xy, mp.ring("leftEyeLower0", "leftEyeUpper0")));
        check(warp, ContourCurve.RIGHT_EYE, PhotoPortrait.points(xy, mp.ring("rightEyeLower0", "rightEyeUpper0")));
        check(warp, ContourCurve.UPPER_LIP, PhotoPortrait.points(xy, PhotoPortrait.upperLip(mp)));
        check(warp, ContourCurve.NOSE, PhotoPortrait.points(xy, new int[] {98, 97, 2, 326, 327}));
    }

    private static void check(float[] warp, ContourCurve c, double[] photo) {
        double sx = 0, sy = 0;
        int n = 0;
        for (int v : ref.curve(c)) {
            double[] t = layout.texel(v);
            int i = (int) Math.min(SIZE - 1, Math.max(0, Math.floor(t[1]))) * SIZE
                    + (int) Math.min(SIZE - 1, Math.max(0, Math.floor(t[0])));
            sx += warp[2 * i];
            sy += warp[2 * i + 1];
            n++;
        }
        double px = 0, py = 0;
        for (int k = 0; k < photo.length; k += 2) {
            px += photo[k];
            py += photo[k + 1];
        }
        px /= photo.length / 2.0;
        py /= photo.length / 2.0;
        double d = Math.hypot(sx / n - px, sy / n - py) / eye;
        assertTrue(d < CURVE_TOLERANCE, c + ": warped centroid " + d + " eye distances from the photo's");
    }

    @Test
    void aMirroredPhotoMirrorsTheWarp() {
        double width = 512;
        double[] m = xy.clone();
        for (int i = 0; i < m.length; i += 2) m[i] = width - m[i];
        float[] a = FaceWarp.of(layout, ref, xy), b = FaceWarp.of(layout, ref, m);
        double worst = 0;
        for (int i = 0; i < a.length; i += 2) {
            worst = Math.max(worst, Math.hypot(b[i] - (width - a[i]), b[i + 1] - a[i + 1]));
        }
        assertTrue(worst / eye < MIRROR_TOLERANCE, "mirrored warp off by " + worst / eye + " eye distances");
    }

    @Test
    void foldedPositionsLieInTheSourceMask() {
        int w = 40, h = 30;
        GrayU8 mask = new GrayU8(w, h);
        for (int y = 10; y < 20; y++) for (int x = 5; x < 25; x++) mask.set(x, y, 1);
        GrayF32[] a = AnalogyGuide.coordinates(w, h);
        GrayF32 bx = new GrayF32(w, h), by = new GrayF32(w, h);
        for (int i = 0; i < w * h; i++) {
            bx.data[i] = (i % w) * 1.3f - 6;
            by.data[i] = (i / w) * 1.2f - 4;
        }
        AnalogyGuide g = new AnalogyGuide(a[0], a[1], bx, by, 1).foldedInto(mask);
        for (int i = 0; i < w * h; i++) {
            int x = (int) Math.floor(g.bx().data[i]), y = (int) Math.floor(g.by().data[i]);
            assertTrue(x >= 0 && y >= 0 && x < w && y < h && mask.get(x, y) != 0,
                    "texel " + i + " folded to (" + g.bx().data[i] + ", " + g.by().data[i] + ") outside the mask");
        }
    }
}
