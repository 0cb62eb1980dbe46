package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.util.Arrays;
import org.facefit.image.Rgba;
import org.facefit.mesh.VertexNormals;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Where {@link HeadReprojection} takes a camera source's colour from: the photo as it is when the segmentation calls
 * that source person (even where an earlier fill replaced it), the earlier fill when it calls it background. The
 * synthetic portrait of {@link HairFillCrownTest} (grey hair above a hairline); the texture before the step is a
 * flat fill colour everywhere, as if every pixel had been replaced.
 */
class HeadReprojectionTest {
    /** At least this share of the crown's vertices must show the hair with the photo as the direct source. */
    static final double MIN_HAIR = 0.9;
    /** At most this share of them may show hair when every source is background (the fill must be used). */
    static final double MAX_HAIR_FROM_FILL = 0.0;
    static final int FILL = 0xFFC88C6E;
    /** The photo's edge rows in {@link #sourcesOffThePhotoTakeNoEdgeColour}: a colour nothing else has. */
    static final int EDGE = 0xFFFF00FF;
    /** The UVs moved up by this share of the texture's height: the crown's camera images leave the photo's top. */
    static final double SHIFT = 0.3;
    /** A texel within this distance (8-bit levels, mean over r, g, b) of {@link #EDGE} took the edge's colour. */
    static final double EDGE_TOL = 60;

    static InterleavedU8 photo;
    static SkinStatistics skin;

    @BeforeAll
    static void setUp() {
        HairFillCrownTest.map();
        photo = HairFillCrownTest.portrait(false);
        boolean[] faceCovered = new boolean[HairFillCrownTest.w * HairFillCrownTest.h];
        int[] tris = HairFillCrownTest.mesh.triangles();
        for (int t : HairFillCrownTest.snap.regionTriangles()) {
            UvRaster.triangle(HairFillCrownTest.uv, tris, t, HairFillCrownTest.w, HairFillCrownTest.h,
                    (x, y, b0, b1, b2) -> faceCovered[y * HairFillCrownTest.w + x] = true);
        }
        skin = SkinStatistics.of(photo, faceCovered);
    }

    /** The share of the crown's vertices that sample hair (not skin, not the fill colour) after the step. */
    static double hairShare(boolean backgroundEverywhere) {
        int w = HairFillCrownTest.w, h = HairFillCrownTest.h, n = w * h;
        int[] filled = new int[n];
        Arrays.fill(filled, FILL);
        boolean[] isFace = new boolean[HairFillCrownTest.mesh.triangleCount()];
        for (int t : HairFillCrownTest.snap.regionTriangles()) isFace[t] = true;
        boolean[] guard = new boolean[n], background = new boolean[n], replaced = new boolean[n];
        Arrays.fill(background, backgroundEverywhere);
        Arrays.fill(replaced, true);
        double cutY = Double.NEGATIVE_INFINITY;
        HeadReprojection.apply(new int[][] {filled}, w, h, HairFillCrownTest.mesh, HairFillCrownTest.uv, isFace, guard,
                VertexNormals.compute(HairFillCrownTest.mesh), cutY, background, replaced, new int[][] {Rgba.toArgb(photo)});
        InterleavedU8 texture = Rgba.fromArgb(w, h, filled);
        int hair = 0;
        for (int v : HairFillCrownTest.crown) {
            double[] uv = HairFillCrownTest.uv;
            int c = Rgba.sampleUv(texture, Math.max(0, Math.min(1, uv[2 * v])), Math.max(0, Math.min(1, uv[2 * v + 1])));
            boolean isSkin = skin.chromaDistance(c) <= RestOfHeadFill.MAX_CHROMA_DISTANCE
                    && skin.lumaDistance(c) <= RestOfHeadFill.MAX_LUMA_DISTANCE;
            if (!isSkin && c != FILL) hair++;
        }
        return hair / (double) HairFillCrownTest.crown.length;
    }

    @Test
    void personSourcesComeFromThePhotoEvenWhereAFillReplacedThem() {
        double share = hairShare(false);
        System.out.printf("reprojection, person sources: hair on %.3f of %d crown vertices%n", share, HairFillCrownTest.crown.length);
        assertTrue(share >= MIN_HAIR, "crown vertices showing the photo's hair: " + share);
    }

    @Test
    void backgroundSourcesBringTheFill() {
        double share = hairShare(true);
        System.out.printf("reprojection, background sources: hair on %.3f of the crown vertices%n", share);
        assertTrue(share <= MAX_HAIR_FROM_FILL, "crown vertices showing hair although every source is background: " + share);
    }

    @Test
    void sourcesOffThePhotoTakeNoEdgeColour() {
        int w = HairFillCrownTest.w, h = HairFillCrownTest.h, n = w * h;
        double[] uv = HairFillCrownTest.uv.clone();
        for (int v = 1; v < uv.length; v += 2) uv[v] += SHIFT;
        int[] direct = Rgba.toArgb(photo);
        for (int y = 0; y < 2; y++) for (int x = 0; x < w; x++) direct[y * w + x] = EDGE;
        int[] filled = new int[n];
        Arrays.fill(filled, FILL);
        boolean[] isFace = new boolean[HairFillCrownTest.mesh.triangleCount()];
        for (int t : HairFillCrownTest.snap.regionTriangles()) isFace[t] = true;
        HeadReprojection.Result r = HeadReprojection.apply(new int[][] {filled}, w, h, HairFillCrownTest.mesh, uv, isFace,
                new boolean[n], VertexNormals.compute(HairFillCrownTest.mesh), Double.NEGATIVE_INFINITY, new boolean[n], null,
                new int[][] {direct});
        int edgeColoured = 0;
        for (int i = 0; i < n; i++) if (r.changed()[i] && MirrorFillSeamTest.colourDistance(filled[i], EDGE) < EDGE_TOL) edgeColoured++;
        System.out.printf("reprojection, UVs %.2f up: %d texels with sources off the photo, %d changed, %d edge-coloured%n",
                SHIFT, r.skipped(), r.pixels(), edgeColoured);
        assertTrue(r.skipped() > 100, "texels whose camera image is off the photo: " + r.skipped());
        assertEquals(0, edgeColoured, "texels that took the photo's edge colour");
    }
}
