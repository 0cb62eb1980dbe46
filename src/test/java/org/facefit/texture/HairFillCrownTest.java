package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.TriangleRaster;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;
import org.facefit.project.Project;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The crown of a person with hair gets hair, and a bald crown stays skin: a synthetic portrait of known truth, the
 * generic head itself photographed by the affine camera of the default project's mapping (so its hair is where the
 * head's surface is above a hairline), grey hair with strands in front of a blue-grey wall, then the rendering
 * texture of that mapping ({@link RestOfHeadFill#prepare}) sampled at the crown's vertices.
 */
class HairFillCrownTest {
    /** At least this share of the crown's vertices that face the camera must sample hair (not skin) with hair. */
    static final double MIN_HAIR_ON_CROWN = 0.9;
    /** At least this share of them must sample skin on the bald head. */
    static final double MIN_SKIN_ON_BALD_CROWN = 0.9;
    /** The hairline above the face border's top, in units of the distance from there to the top of the head. */
    static final double HAIRLINE = 0.4;
    /** The crown's vertices: visibility n·d at least this (the front of the crown, which the photo shows). */
    static final double CROWN_VISIBILITY = 0.3;
    static final int SKIN = 0xFFDEAA8C, WALL = 0xFF6E82A0;

    static Mesh mesh;
    static MappingSnapshot snap;
    static double[] uv;
    static int w, h;
    static double hairline;
    static int[] crown;

    @BeforeAll
    static void map() {
        mesh = EmbeddedData.genericHead();
        w = 512;
        h = 512;
        MappingSession s = new MappingSession(Project.defaultProject(), mesh, w, h);
        s.solve();
        snap = s.snapshot();
        uv = snap.uv();
        boolean[] face = OpeningCaps.faceVertices(mesh, snap.regionTriangles());
        double borderTop = Double.NEGATIVE_INFINITY, top = Double.NEGATIVE_INFINITY;
        for (int v = 0; v < mesh.vertexCount(); v++) {
            top = Math.max(top, mesh.y(v));
            if (face[v]) borderTop = Math.max(borderTop, mesh.y(v));
        }
        hairline = borderTop + HAIRLINE * (top - borderTop);
        double[] normals = VertexNormals.compute(mesh);
        AffineCamera camera = AffineCamera.fit(mesh.positions(), uv, face, normals, w, h);
        assertNotNull(camera);
        int count = 0;
        int[] ids = new int[mesh.vertexCount()];
        for (int v = 0; v < mesh.vertexCount(); v++) {
            if (!face[v] && mesh.y(v) > hairline + 0.1 && camera.visibility(normals, v) >= CROWN_VISIBILITY) ids[count++] = v;
        }
        crown = java.util.Arrays.copyOf(ids, count);
        assertTrue(count >= 15, "the crown has vertices facing the camera: " + count);
    }

    /**
     * The generic head as the camera of the mapping sees it: per pixel the nearest surface point (z-buffer along the
     * viewing direction), skin below the hairline and hair (grey strands, or skin when bald) above it, the wall
     * elsewhere; ±6 levels of noise everywhere.
     */
    static InterleavedU8 portrait(boolean bald) {
        double[] pos = mesh.positions(), normals = VertexNormals.compute(mesh);
        boolean[] face = OpeningCaps.faceVertices(mesh, snap.regionTriangles());
        AffineCamera camera = AffineCamera.fit(pos, uv, face, normals, w, h);
        double[] d = camera.viewDirection();
        double[] depth = new double[w * h];
        java.util.Arrays.fill(depth, Double.NEGATIVE_INFINITY);
        int[] argb = new int[w * h];
        java.util.Arrays.fill(argb, WALL);
        int[] t = mesh.triangles();
        Random noise = new Random(12);
        for (int f = 0; f < mesh.triangleCount(); f++) {
            int a = t[3 * f], b = t[3 * f + 1], c = t[3 * f + 2];
            double da = dot(pos, a, d), db = dot(pos, b, d), dc = dot(pos, c, d);
            double ya = pos[3 * a + 1], yb = pos[3 * b + 1], yc = pos[3 * c + 1];
            TriangleRaster.pixels(w, h, 1e-9).fill(camera.px(pos, a), camera.py(pos, a), camera.px(pos, b), camera.py(pos, b),
                    camera.px(pos, c), camera.py(pos, c), (x, y, b0, b1, b2) -> {
                        int i = y * w + x;
                        double z = b0 * da + b1 * db + b2 * dc;
                        if (z <= depth[i]) return;
                        depth[i] = z;
                        boolean hair = !bald && b0 * ya + b1 * yb + b2 * yc > hairline;
                        argb[i] = hair ? strand(x, y) : SKIN;
                    });
        }
        for (int i = 0; i < argb.length; i++) argb[i] = jitter(argb[i], noise);
        return Rgba.fromArgb(w, h, argb);
    }

    /** Grey-white hair: luma 150–215 in strands running down and a little sideways, chroma neutral. */
    static int strand(int x, int y) {
        double s = 0.5 + 0.5 * Math.sin(0.9 * x + 0.25 * y) * Math.sin(0.13 * x - 0.05 * y);
        int g = (int) Math.round(150 + 65 * s);
        return Rgba.pack(255, g, g, g - 3);
    }

    static int jitter(int argb, Random r) {
        int red = clamp(((argb >> 16) & 255) + r.nextInt(13) - 6);
        int green = clamp(((argb >> 8) & 255) + r.nextInt(13) - 6);
        int blue = clamp((argb & 255) + r.nextInt(13) - 6);
        return Rgba.pack(255, red, green, blue);
    }

    static int clamp(int v) { return Math.max(0, Math.min(255, v)); }

    static double dot(double[] pos, int v, double[] d) {
        return pos[3 * v] * d[0] + pos[3 * v + 1] * d[1] + pos[3 * v + 2] * d[2];
    }

    /** Share of the crown's vertices whose texture sample is skin (within the rule's bounds of the face's skin). */
    static double skinShare(InterleavedU8 texture, SkinStatistics skin) {
        int ok = 0;
        for (int v : crown) {
            int c = Rgba.sampleUv(texture, Math.max(0, Math.min(1, uv[2 * v])), Math.max(0, Math.min(1, uv[2 * v + 1])));
            if (skin.chromaDistance(c) <= RestOfHeadFill.MAX_CHROMA_DISTANCE
                    && skin.lumaDistance(c) <= RestOfHeadFill.MAX_LUMA_DISTANCE) ok++;
        }
        return ok / (double) crown.length;
    }

    @Test
    void aCrownWithHairSamplesHair() {
        InterleavedU8 photo = portrait(false);
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, mesh, snap, RestOfHeadFill.Config.DEFAULT);
        double before = 1 - skinShare(photo, r.skin()), after = 1 - skinShare(r.texture(), r.skin());
        System.out.printf("crown with hair: %d vertices, hair %.3f at the rest-of-head UVs, %.3f after the fill%n",
                crown.length, before, after);
        assertTrue(after >= MIN_HAIR_ON_CROWN, "crown vertices sampling hair after the fill: " + after + " (the photo at their UVs: "
                + before + ")");
    }

    @Test
    void aBaldCrownStaysSkin() {
        InterleavedU8 photo = portrait(true);
        RestOfHeadFill.Result r = RestOfHeadFill.prepare(photo, mesh, snap, RestOfHeadFill.Config.DEFAULT);
        double after = skinShare(r.texture(), r.skin());
        System.out.printf("bald crown: skin %.3f after the fill%n", after);
        assertTrue(after >= MIN_SKIN_ON_BALD_CROWN, "bald crown vertices sampling skin after the fill: " + after);
    }
}
