package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Test;

class SubdivisionTest {
    /** Round-off of sums of a few weighted coordinates of magnitude ~1. */
    static final double TOL_COORD = 1e-12;
    /** Round-off of the summed area of thousands of triangles of the head (decimetres²). */
    static final double TOL_AREA_REL = 1e-10;

    private static int euler(Mesh m) {
        return m.vertexCount() - MeshTopology.of(m).edgeCount() + m.triangleCount();
    }

    @Test
    void countsPerLevelAndEulerCharacteristic() {
        Mesh head = EmbeddedData.genericHead();
        Mesh m = head;
        for (int level = 1; level <= 2; level++) {
            int e = MeshTopology.of(m).edgeCount();
            Mesh next = Subdivision.loop(m, 1);
            assertEquals(m.vertexCount() + e, next.vertexCount(), "V' = V + E at level " + level);
            assertEquals(4 * m.triangleCount(), next.triangleCount(), "F' = 4F at level " + level);
            assertEquals(euler(head), euler(next), "Euler characteristic at level " + level);
            m = next;
        }
        Mesh two = Subdivision.loop(head, 2);
        assertEquals(m.vertexCount(), two.vertexCount());
        assertEquals(4, MeshTopology.of(two).boundaryLoops().size(), "holes stay holes");
        assertTrue(MeshValidation.validate(two).isClean(), MeshValidation.validate(two).summary());
    }

    @Test
    void midpointKeepsOriginalVerticesAndArea() {
        Mesh head = EmbeddedData.genericHead();
        Mesh m = Subdivision.midpoint(head, 2);
        assertArrayEquals(head.positions(), java.util.Arrays.copyOf(m.positions(), head.positions().length), TOL_COORD);
        double a0 = TriangleGeometry.totalArea(head), a2 = TriangleGeometry.totalArea(m);
        assertEquals(a0, a2, TOL_AREA_REL * a0, "a linear split does not change the surface");
        assertEquals(16 * head.triangleCount(), m.triangleCount());
        assertEquals(euler(head), euler(m));
    }

    @Test
    void edgeVertexIsAtTheEdgeMidpointForMidpointAndLoopWeightsForLoop() {
        Mesh tet = TestMeshes.tetrahedron();
        MeshTopology topo = MeshTopology.of(tet);
        Mesh mid = Subdivision.midpoint(tet, 1), loop = Subdivision.loop(tet, 1);
        double[] x = tet.positions();
        for (int e = 0; e < topo.edgeCount(); e++) {
            int a = topo.edgeA(e), b = topo.edgeB(e);
            // In a tetrahedron the two opposite vertices of an edge are the other two vertices.
            int c = -1, d = -1;
            for (int v = 0; v < 4; v++) if (v != a && v != b) { if (c < 0) c = v; else d = v; }
            for (int k = 0; k < 3; k++) {
                assertEquals((x[3 * a + k] + x[3 * b + k]) / 2, mid.positions()[3 * (4 + e) + k], TOL_COORD);
                assertEquals(3.0 / 8 * (x[3 * a + k] + x[3 * b + k]) + 1.0 / 8 * (x[3 * c + k] + x[3 * d + k]), loop.positions()[3 * (4 + e) + k], TOL_COORD);
            }
        }
        // Valence 3: beta = (5/8 − (3/8 + cos(2π/3)/4)²)/3 = 3/16; the centroid is the origin, so the
        // neighbours sum to −v and v moves to (1 − 9/16) v − 3/16 v = v / 4.
        for (int v = 0; v < 4; v++) for (int k = 0; k < 3; k++) assertEquals(x[3 * v + k] / 4, loop.positions()[3 * v + k], TOL_COORD);
    }

    /** Distance of an old vertex from its limit position after 5 levels: the error falls ~3/8 per level. */
    static final double TOL_LIMIT = 0.01;

    @Test
    void loopShrinksAClosedConvexMeshTowardItsLimit() {
        Mesh m = TestMeshes.octahedron();
        // Limit position of a vertex of valence n (Hoppe et al. 1994, from the eigenvectors of Loop's
        // rule): (1 − nχ) v + χ Σ neighbours, χ = 1 / (3 / (8β) + n). For the octahedron's vertex
        // (1, 0, 0) the neighbours sum to 0, so its limit is (1 − 4χ, 0, 0).
        double beta = Subdivision.loopBeta(4), chi = 1 / (3 / (8 * beta) + 4), limit = 1 - 4 * chi;
        double previous = TriangleGeometry.signedVolume(m.positions(), m.triangles(), null);
        double previousError = Math.abs(m.x(0) - limit);
        for (int level = 1; level <= 5; level++) {
            m = Subdivision.loop(m, 1);
            double vol = TriangleGeometry.signedVolume(m.positions(), m.triangles(), null);
            assertTrue(vol < previous, "a convex control mesh encloses its Loop surface: volume falls at level " + level);
            double error = Math.abs(m.x(0) - limit);
            assertTrue(error < previousError, "vertex 0 approaches its limit position at level " + level);
            assertEquals(0, m.y(0), TOL_COORD, "symmetry keeps vertex 0 on the x axis");
            previous = vol;
            previousError = error;
        }
        assertEquals(limit, m.x(0), TOL_LIMIT);
    }

    @Test
    void flatGridStaysFlatAndBoundaryFollowsTheBoundaryRule() {
        Mesh g = TestMeshes.grid(4);
        Mesh s = Subdivision.loop(g, 2);
        for (int v = 0; v < s.vertexCount(); v++) assertEquals(0, s.z(v), TOL_COORD, "affine invariance keeps the plane");
        MeshTopology topo = MeshTopology.of(s);
        for (int[] loop : topo.boundaryLoops()) {
            for (int v : loop) {
                double x = s.x(v), y = s.y(v);
                assertTrue(x > -TOL_COORD && y > -TOL_COORD && x < 3 + TOL_COORD && y < 3 + TOL_COORD, "boundary vertex " + v + " inside the square");
                // The boundary is a cubic B-spline of the boundary polygon: its middle span on each side
                // depends only on that side's four collinear control points, so it lies on the side.
                if (x >= 1 && x <= 2) assertTrue(Math.abs(y) < TOL_COORD || Math.abs(y - 3) < TOL_COORD, "vertex " + v + " on the bottom or top side");
                if (y >= 1 && y <= 2) assertTrue(Math.abs(x) < TOL_COORD || Math.abs(x - 3) < TOL_COORD, "vertex " + v + " on the left or right side");
            }
        }
        // The boundary rule at the corner (0,0): 3/4 (0,0) + 1/8 ((1,0) + (0,1)) after one level.
        Mesh one = Subdivision.loop(g, 1);
        assertEquals(0.125, one.x(0), TOL_COORD);
        assertEquals(0.125, one.y(0), TOL_COORD);
    }

    @Test
    void uvsAreInterpolatedLinearlyAndSeamsStaySeams() {
        // Two triangles sharing edge 1-2, each with its own UV copies (a seam along the shared edge).
        double[] x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        int[] t = {0, 1, 2, 2, 1, 3};
        double[] uv = {0, 0, 0.5, 0, 0, 0.5, 0.9, 0.9, 0.9, 0.6, 0.6, 0.6};
        int[] tuv = {0, 1, 2, 3, 4, 5};
        Mesh m = Mesh.builder(x, t).texCoords(uv, tuv).build();
        Mesh s = Subdivision.midpoint(m, 1);
        // 6 corner UVs + 3 edge midpoints per triangle (the shared edge's UV pairs differ).
        assertEquals(12, s.texCoords().length / 2);
        for (int c = 0; c < s.triangles().length; c++) {
            // Midpoint subdivision maps UV linearly: u = 0.5 x on triangle 0 (left of the seam).
            int child = c / 3;
            if (child >= 4) continue;
            int v = s.triangles()[c];
            int k = s.triangleTexCoords()[c];
            assertEquals(0.5 * s.x(v), s.texCoords()[2 * k], TOL_COORD);
            assertEquals(0.5 * s.y(v), s.texCoords()[2 * k + 1], TOL_COORD);
        }
        // Without a seam the shared edge's midpoint UV is shared: 4 vertex UVs + 5 edges.
        Mesh shared = Subdivision.midpoint(Mesh.builder(x, t).texCoords(new double[] {0, 0, 1, 0, 0, 1, 1, 1}, null).build(), 1);
        assertEquals(9, shared.texCoords().length / 2);
        assertArrayEquals(shared.triangles(), shared.triangleTexCoords(), "per-vertex UVs stay per vertex");
    }

    @Test
    void vertexColoursAreInterpolatedLinearly() {
        Mesh tet = TestMeshes.tetrahedron();
        double[] rgb = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
        Mesh m = Mesh.builder(tet.positions().clone(), tet.triangles().clone()).vertexColors(rgb).build();
        Mesh s = Subdivision.loop(m, 1);
        MeshTopology topo = MeshTopology.of(m);
        for (int e = 0; e < topo.edgeCount(); e++) {
            for (int k = 0; k < 3; k++) {
                assertEquals((rgb[3 * topo.edgeA(e) + k] + rgb[3 * topo.edgeB(e) + k]) / 2, s.vertexColors()[3 * (4 + e) + k], TOL_COORD);
            }
        }
        assertArrayEquals(rgb, java.util.Arrays.copyOf(s.vertexColors(), 12), TOL_COORD);
    }

    @Test
    void groupsAndSourceFacesPassToChildren() {
        Mesh head = EmbeddedData.genericHead();
        Mesh s = Subdivision.loop(head, 1);
        for (int t = 0; t < head.triangleCount(); t++) {
            for (int k = 0; k < 4; k++) {
                assertEquals(head.triangleGroups()[t], s.triangleGroups()[4 * t + k]);
                assertEquals(head.triangleSourceFaces()[t], s.triangleSourceFaces()[4 * t + k]);
            }
        }
        assertEquals(head.groups(), s.groups());
    }

    @Test
    void childrenKeepTheParentsOrientation() {
        Mesh s = Subdivision.loop(TestMeshes.octahedron(), 2);
        assertTrue(MeshValidation.validate(s).isClean());
        assertTrue(TriangleGeometry.signedVolume(s.positions(), s.triangles(), null) > 0);
    }

    @Test
    void rejectsNegativeLevelsAndDegenerateTriangles() {
        assertThrows(IllegalArgumentException.class, () -> Subdivision.loop(TestMeshes.tetrahedron(), -1));
        Mesh bad = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2, 0, 0, 1});
        assertThrows(IllegalArgumentException.class, () -> Subdivision.midpoint(bad, 1));
        assertEquals(4, Subdivision.loop(TestMeshes.tetrahedron(), 0).vertexCount());
    }
}
