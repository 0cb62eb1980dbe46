package org.facefit.render;

import static org.junit.jupiter.api.Assertions.*;

import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

class CornerArraysTest {
    static final double TOL = 1e-6;

    /** Two triangles of the unit square in the z = 0 plane, counter-clockwise seen from +z, with a UV seam on corner 5. */
    static Mesh square() {
        double[] p = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        int[] t = {0, 1, 2, 0, 2, 3};
        double[] uv = {0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5};
        int[] tc = {0, 1, 2, 0, 2, 4};
        return Mesh.builder(p, t).texCoords(uv, tc).build();
    }

    @Test
    void expandsPositionsAndPerCornerUvs() {
        Mesh m = square();
        float[] pos = CornerArrays.positions(m, null);
        float[] uv = CornerArrays.texCoords(m, null);
        assertEquals(18, pos.length);
        assertEquals(12, uv.length);
        // Corner 4 is vertex 2 = (1, 1, 0); corner 5 is vertex 3 with the seam UV (0.5, 0.5).
        assertEquals(1, pos[12], TOL);
        assertEquals(1, pos[13], TOL);
        assertEquals(0.5, uv[10], TOL);
        assertEquals(0.5, uv[11], TOL);
    }

    @Test
    void smoothNormalsOfAFlatCounterClockwiseSquarePointAlongPlusZ() {
        float[] n = CornerArrays.normals(square(), null);
        for (int c = 0; c < 6; c++) {
            assertEquals(0, n[3 * c], TOL);
            assertEquals(0, n[3 * c + 1], TOL);
            assertEquals(1, n[3 * c + 2], TOL);
        }
    }

    @Test
    void smoothNormalsAverageAcrossAFold() {
        // Two triangles sharing edge (0,1) along x, folded by 90°: one in z = 0 (normal +z), one in y = 0 (normal -y).
        double[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1};
        int[] t = {0, 1, 2, 1, 0, 3};
        double[] vn = CornerArrays.smoothVertexNormals(Mesh.of(p, t));
        double s = Math.sqrt(0.5);
        assertEquals(0, vn[0], TOL);
        assertEquals(-s, vn[1], TOL);
        assertEquals(s, vn[2], TOL);
        assertEquals(1, vn[8], TOL, "vertex 2 only in the z = 0 triangle");
    }

    @Test
    void triangleScalarsMarkNaNAsMissing() {
        float[] s = CornerArrays.triangleScalars(new float[] {0.25f, Float.NaN}, 2, null);
        assertEquals(12, s.length);
        assertEquals(0.25, s[4], TOL);
        assertEquals(1, s[5], TOL);
        assertEquals(0, s[7], TOL);
        float[] none = CornerArrays.triangleScalars(null, 2, null);
        for (int i = 1; i < none.length; i += 2) assertEquals(0, none[i], TOL);
    }

    @Test
    void boundsOfAMeshAndItsRadius() {
        Bounds b = Bounds.of(square());
        assertEquals(0.5, b.centreX(), TOL);
        assertEquals(Math.sqrt(2) / 2, b.radius(), TOL);
    }
}
