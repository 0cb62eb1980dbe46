package org.facefit.correspond;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

class SurfacePointTest {
    static final double TOL = 1e-12;

    @Test
    void barycentricPointInterpolatesTheCornersAndFollowsThemWhenTheyMove() {
        Mesh m = GridMeshes.grid(2);
        // triangle 0: (0,0), (1,0), (1,1)
        SurfacePoint p = SurfacePoint.onTriangle(0, 0.6, 0.3, 0.1);
        double[] q = p.position(m, new double[3]);
        assertEquals(0.4, q[0], TOL);
        assertEquals(0.1, q[1], TOL);
        assertEquals(0, p.nearestVertex(m), "corner 0 has the largest weight and is nearest");
        m.positions()[2] = 4; // lift corner 0 to z = 4
        m.markPositionsChanged();
        assertEquals(0.6 * 4, p.position(m, q)[2], TOL);
    }

    @Test
    void validityAgainstAMesh() {
        Mesh m = GridMeshes.grid(2);
        assertTrue(SurfacePoint.ofVertex(8).isValidFor(m));
        assertFalse(SurfacePoint.ofVertex(9).isValidFor(m));
        assertFalse(SurfacePoint.onTriangle(8, 1, 0, 0).isValidFor(m));
    }

    @Test
    void texturePointToUv() {
        TexturePoint t = new TexturePoint(128, 384);
        assertEquals(0.25, t.u(512), TOL);
        assertEquals(0.25, t.v(512), TOL, "v is up, y is down");
        assertTrue(t.isInside(512, 512));
        assertFalse(new TexturePoint(-0.5, 3).isInside(512, 512));
    }
}
