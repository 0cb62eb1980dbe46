package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.mesh.Mesh;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;
import org.junit.jupiter.api.Test;

class HeadExtensionTest {
    static final double TOL_EXACT = 1e-12;
    /**
     * Fraction of the triangles outside the face allowed to fold: no embedding theorem holds for the
     * annulus (see HeadExtension); measured 136 of 2400 (5.7 %) on the embedded head, near the ears
     * and the neck hole. This bounds regressions, it is not a guarantee.
     */
    static final double MAX_FOLDED_FRACTION_OUTSIDE = 0.08;

    @Test
    void extendsTheFaceUVsContinuouslyOverTheHead() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        int[] outer = face.outerLoop(head.positions());
        Parameterizer par = new Parameterizer();
        par.precompute(head.positions(), face, outer);
        double[] uv = new double[2 * head.vertexCount()];
        par.solve(BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5), uv);
        double[] all = HeadExtension.extend(head, face, uv);
        for (int v : face.vertices()) {
            assertEquals(uv[2 * v], all[2 * v], TOL_EXACT);
            assertEquals(uv[2 * v + 1], all[2 * v + 1], TOL_EXACT);
        }
        for (double x : all) assertTrue(Double.isFinite(x));
        MappingQuality q = MappingQualityMeter.measure(head.positions(), head.triangles(), all, new int[0], new double[0], 512, 512);
        int outside = head.triangleCount() - face.triangleIds().length;
        assertTrue(q.flippedTriangles() <= MAX_FOLDED_FRACTION_OUTSIDE * outside, q.summary());
        assertEquals(0, q.degenerateTriangles(), q.summary());
        // the face itself keeps its orientation: none of the folds are inside it
        boolean[] flipped = q.triangleFlipped();
        for (int t : face.triangleIds()) assertTrue(!flipped[t], "face triangle " + t + " flipped");
    }
}
