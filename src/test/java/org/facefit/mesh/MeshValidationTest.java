package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.ValidationReport.Kind;
import org.junit.jupiter.api.Test;

class MeshValidationTest {

    @Test
    void tetrahedronIsClean() {
        ValidationReport r = MeshValidation.validate(TestMeshes.tetrahedron());
        assertTrue(r.isClean(), r.summary());
        assertEquals(0, r.boundaryLoopCount());
        assertEquals(1, r.componentCount());
        assertTrue(r.summary().contains("no problems found"));
    }

    @Test
    void headIsCleanWithFourLoops() {
        ValidationReport r = MeshValidation.validate(EmbeddedData.genericHead());
        // MakeHuman's base mesh is a modelled, closed-quad surface: no degenerate faces, one component.
        assertTrue(r.isClean(), r.summary());
        assertEquals(4, r.boundaryLoopCount(), "neck, mouth, two eyes");
        assertEquals(1, r.componentCount());
        assertEquals(0, r.count(Kind.NON_MANIFOLD_EDGES));
    }

    @Test
    void bowTieIsReportedAtItsPinchVertex() {
        ValidationReport r = MeshValidation.validate(TestMeshes.bowTie());
        assertEquals(1, r.count(Kind.NON_MANIFOLD_VERTICES));
        assertArrayEquals(new int[] {0}, r.problem(Kind.NON_MANIFOLD_VERTICES).orElseThrow().firstIds());
        assertEquals(2, r.componentCount(), "edge-connected components: the two wings");
        assertEquals(1, r.problems().size(), r.summary());
    }

    @Test
    void nonManifoldEdgeIsReported() {
        double[] x = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
        ValidationReport r = MeshValidation.validate(Mesh.of(x, new int[] {0, 1, 2, 1, 0, 3, 0, 1, 4}));
        assertEquals(1, r.count(Kind.NON_MANIFOLD_EDGES));
        assertEquals(0, r.count(Kind.NON_MANIFOLD_VERTICES), "vertices on a non-manifold edge are reported by the edge");
    }

    @Test
    void moebiusStripHasAnInconsistentEdge() {
        ValidationReport r = MeshValidation.validate(TestMeshes.moebius(12));
        assertTrue(r.count(Kind.INCONSISTENT_ORIENTATION) >= 1, r.summary());
        assertEquals(1, r.boundaryLoopCount(), "a Möbius strip has one boundary curve");
        assertEquals(1, r.componentCount());
    }

    @Test
    void flippedTriangleGivesThreeInconsistentEdges() {
        ValidationReport r = MeshValidation.validate(TestMeshes.flipped(TestMeshes.tetrahedron(), 2));
        assertEquals(3, r.count(Kind.INCONSISTENT_ORIENTATION));
    }

    @Test
    void everyKindOfElementProblemIsCounted() {
        double[] x = {
            0, 0, 0, 1, 0, 0, 0, 1, 0,   // 0-2 a good triangle
            2, 0, 0,                     // 3 collinear with 0 and 1
            5, 5, 5,                     // 4 unreferenced
            Double.NaN, 0, 0,            // 5 NaN
            1, 1, 0};                    // 6
        int[] t = {
            0, 1, 2,     // 0 good
            0, 1, 3,     // 1 zero area (collinear)
            1, 1, 2,     // 2 degenerate
            2, 1, 0,     // 3 duplicate of 0 (reversed)
            1, 6, 2,     // 4 good
            1, 5, 6};    // 5 touches NaN
        ValidationReport r = MeshValidation.validate(Mesh.of(x, t));
        assertEquals(1, r.count(Kind.NON_FINITE_COORDINATES));
        assertArrayEquals(new int[] {5}, r.problem(Kind.NON_FINITE_COORDINATES).orElseThrow().firstIds());
        assertEquals(1, r.count(Kind.UNREFERENCED_VERTICES));
        assertArrayEquals(new int[] {4}, r.problem(Kind.UNREFERENCED_VERTICES).orElseThrow().firstIds());
        assertArrayEquals(new int[] {2}, r.problem(Kind.DEGENERATE_TRIANGLES).orElseThrow().firstIds());
        assertArrayEquals(new int[] {1}, r.problem(Kind.ZERO_AREA_TRIANGLES).orElseThrow().firstIds());
        assertArrayEquals(new int[] {3}, r.problem(Kind.DUPLICATE_TRIANGLES).orElseThrow().firstIds());
        String s = r.summary();
        assertTrue(s.contains("1 unreferenced vertex: vertex 4"), s);
        assertTrue(s.contains("1 duplicate triangle"), s);
        assertFalse(r.isClean());
    }

    @Test
    void manyProblemsKeepOnlyTheFirstIds() {
        int n = 30;
        double[] x = new double[3 * (n + 3)];
        x[3] = 1;
        x[7] = 1;
        int[] t = new int[3 * (n + 1)];
        t[0] = 0; t[1] = 1; t[2] = 2;
        for (int i = 1; i <= n; i++) { t[3 * i] = 0; t[3 * i + 1] = 1; t[3 * i + 2] = 2; }
        ValidationReport.Problem p = MeshValidation.validate(Mesh.of(x, t)).problem(Kind.DUPLICATE_TRIANGLES).orElseThrow();
        assertEquals(n, p.count());
        assertEquals(ValidationReport.MAX_IDS, p.firstIds().length);
        assertEquals(1, p.firstIds()[0]);
        assertTrue(p.describe().endsWith("…"));
    }
}
