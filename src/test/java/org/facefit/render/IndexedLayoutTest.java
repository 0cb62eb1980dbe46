package org.facefit.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

class IndexedLayoutTest {
    static final double TOL = 1e-6;

    @Test
    void sharesVerticesAndSplitsOnlyWhereTheUvsDiffer() {
        // CornerArraysTest.square(): vertex 3 has UV 3 in no corner and UV 4 in corner 5; vertices 0 and 2 are shared with one UV each.
        Mesh m = CornerArraysTest.square();
        IndexedLayout l = IndexedLayout.of(m, null);
        assertEquals(4, l.vertexCount(), "4 distinct (vertex, uv) pairs among 6 corners");
        assertEquals(l.indices[0], l.indices[3], "corner 0 and 3: vertex 0, uv 0");
        assertEquals(l.indices[2], l.indices[4], "corner 2 and 4: vertex 2, uv 2");
        float[] uv = l.texCoords(m, null), pos = l.positions(m, null), n = l.normals(m, null, null);
        int g = l.indices[5];
        assertEquals(0.5, uv[2 * g], TOL);
        assertEquals(0.5, uv[2 * g + 1], TOL);
        assertEquals(0, pos[3 * g], TOL);
        assertEquals(1, pos[3 * g + 1], TOL);
        assertEquals(1, n[3 * g + 2], TOL, "flat square: normal +z");
        // The same corner arrays in new array objects: the layout is kept.
        Mesh same = Mesh.builder(m.positions(), m.triangles().clone()).texCoords(m.texCoords(), m.triangleTexCoords().clone()).build();
        assertSame(l, IndexedLayout.of(same, l));
    }

    @Test
    void layoutsOfTheSameCornersAreTheSameAndOthersAreNot() {
        Mesh m = CornerArraysTest.square();
        IndexedLayout a = IndexedLayout.of(m, null), b = IndexedLayout.of(m, null);
        org.junit.jupiter.api.Assertions.assertNotSame(a, b, "built twice (the drag worker keeps its own)");
        org.junit.jupiter.api.Assertions.assertTrue(a.sameAs(b) && b.sameAs(a), "the same corners: the same layout");
        int[] tc = m.triangleTexCoords().clone();
        tc[5] = tc[2];
        Mesh other = Mesh.builder(m.positions(), m.triangles().clone()).texCoords(m.texCoords(), tc).build();
        org.junit.jupiter.api.Assertions.assertFalse(a.sameAs(IndexedLayout.of(other, null)), "one UV corner differs");
        org.junit.jupiter.api.Assertions.assertFalse(a.sameAs(null));
    }

    @Test
    void aSeamSplitsAVertexIntoOneGlVertexPerUv() {
        double[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        int[] t = {0, 1, 2, 1, 3, 2};
        double[] uv = {0, 0, 1, 0, 0, 1, 1, 1, 0.9, 0.1};
        int[] tc = {0, 1, 2, 4, 3, 2}; // vertex 1 has uv 1 in the first triangle, uv 4 in the second
        IndexedLayout l = IndexedLayout.of(Mesh.builder(p, t).texCoords(uv, tc).build(), null);
        assertEquals(5, l.vertexCount());
        assertEquals(l.indices[2], l.indices[5], "vertex 2 with uv 2 in both triangles is shared");
    }
}
