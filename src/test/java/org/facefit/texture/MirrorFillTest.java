package org.facefit.texture;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.VertexNormals;
import org.junit.jupiter.api.Test;

/**
 * The hidden side from the visible side: the generic head's mirror table (geometric, checked once against
 * MakeHuman's hm08.mirror through the head's hm08 index table: all 3,260 vertices agree), the affine camera's
 * viewing direction, and which side is copied for a frontal and a turned view.
 */
class MirrorFillTest {
    static final int W = 400, H = 400;
    /** The recovered viewing direction within this angle (radians) of the true one. */
    static final double DIRECTION_TOL = Math.toRadians(1);

    @Test
    void theGenericHeadsMirrorIsAnInvolutionOverEveryVertex() {
        Mesh head = EmbeddedData.genericHead();
        int[] m = MirrorFill.mirror(head);
        for (int v = 0; v < m.length; v++) {
            assertTrue(m[v] >= 0, "vertex " + v + " has a mirror");
            assertEquals(v, m[m[v]], "mirror of the mirror of " + v);
        }
    }

    @Test
    void frontalCopiesNothingTurnedCopiesTheHiddenSideOnly() {
        Mesh head = EmbeddedData.genericHead();
        double[] n = VertexNormals.compute(head);
        int[] mirror = MirrorFill.mirror(head);
        boolean[] faceVertex = new boolean[head.vertexCount()];
        double[] p = head.positions();
        for (int v = 0; v < faceVertex.length; v++) faceVertex[v] = p[3 * v + 2] > 0.5 * maxZ(p) && Math.abs(p[3 * v]) < 0.4;
        boolean[] isFace = new boolean[head.triangleCount()];
        int[] t = head.triangles();
        for (int f = 0; f < isFace.length; f++) isFace[f] = faceVertex[t[3 * f]] && faceVertex[t[3 * f + 1]] && faceVertex[t[3 * f + 2]];
        assertEquals(0, copies(head, n, mirror, faceVertex, isFace, 0)[2], "frontal: both sides alike, nothing copied");
        int[] turned = copies(head, n, mirror, faceVertex, isFace, Math.toRadians(20));
        assertTrue(turned[2] > 0, "turned 20°: the hidden side is copied");
        // the camera turned toward +x: the -x side is the hidden one (the projection overlaps front and back, so
        // triangles of the visible side share some copied pixels)
        assertTrue(turned[0] > turned[1], "the hidden side's triangles hold the copies: " + turned[0] + " on -x, " + turned[1] + " on +x");
    }

    /** UV = the head seen by an orthographic camera turned by {@code yaw} about y; pixels copied on the -x and +x side, total. */
    private static int[] copies(Mesh head, double[] n, int[] mirror, boolean[] faceVertex, boolean[] isFace, double yaw) {
        double[] p = head.positions();
        double[] uv = new double[2 * head.vertexCount()];
        double c = Math.cos(yaw), s = Math.sin(yaw);
        Bounds box = Bounds.of(head);
        double scale = 0.8 / Math.max(box.sizeX(), Math.max(box.sizeY(), box.sizeZ())), midY = box.minY() + box.sizeY() / 2;
        for (int v = 0; v < head.vertexCount(); v++) {
            double x = c * p[3 * v] - s * p[3 * v + 2];
            uv[2 * v] = 0.5 + scale * x;
            uv[2 * v + 1] = 0.5 + scale * (p[3 * v + 1] - midY);
        }
        double[] d = MirrorFill.viewDirection(p, uv, faceVertex, n, W, H);
        double angle = Math.acos(Math.min(1, d[0] * s + d[2] * c));
        assertTrue(angle < DIRECTION_TOL, "viewing direction " + d[0] + ", " + d[1] + ", " + d[2] + " for yaw " + yaw);
        int[][] images = {new int[W * H]};
        for (int i = 0; i < W * H; i++) images[0][i] = 0xFF000000 | i;
        boolean[] copied = MirrorFill.apply(images, W, H, head, uv, isFace, new boolean[W * H], mirror, n, d);
        int[] out = new int[3];
        int[] t = head.triangles();
        for (int f = 0; f < head.triangleCount(); f++) {
            int a = t[3 * f];
            boolean[] any = {false};
            UvRaster.triangle(uv, t, f, W, H, (x, y, b0, b1, b2) -> any[0] |= copied[y * W + x]);
            if (any[0]) out[p[3 * a] < 0 ? 0 : 1]++;
        }
        for (boolean b : copied) if (b) out[2]++;
        return out;
    }

    private static double maxZ(double[] p) {
        double m = Double.NEGATIVE_INFINITY;
        for (int i = 2; i < p.length; i += 3) m = Math.max(m, p[i]);
        return m;
    }
}
