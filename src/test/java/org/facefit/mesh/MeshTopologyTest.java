package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import org.facefit.data.EmbeddedData;
import org.junit.jupiter.api.Test;

class MeshTopologyTest {

    /**
     * Every manifold vertex's ring is in fan order: fan triangle i holds v, r_i and r_(i+1), and
     * (for consistently oriented input) in that cyclic corner order, i.e. counter-clockwise.
     */
    static void assertOrderedRings(Mesh m, MeshTopology topo, boolean checkOrientation) {
        int[] tri = m.triangles();
        for (int v = 0; v < m.vertexCount(); v++) {
            if (!topo.isManifoldVertex(v)) continue;
            int[] r = topo.orderedRing(v), fan = topo.orderedFan(v);
            boolean boundary = topo.isBoundaryVertex(v);
            assertEquals(boundary ? r.length - 1 : r.length, fan.length, "fan size of vertex " + v);
            for (int i = 0; i < fan.length; i++) {
                int a = r[i], b = r[(i + 1) % r.length], t = fan[i];
                Set<Integer> s = Set.of(tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
                assertEquals(Set.of(v, a, b), s, "vertex " + v + " fan triangle " + i);
                if (checkOrientation) {
                    int c = tri[3 * t] == v ? 0 : tri[3 * t + 1] == v ? 1 : 2;
                    assertEquals(a, tri[3 * t + (c + 1) % 3], "counter-clockwise ring at vertex " + v);
                }
            }
            if (boundary) {
                assertTrue(topo.isBoundaryEdge(topo.edgeBetween(v, r[0])), "ring of boundary vertex " + v + " starts on the boundary");
                assertTrue(topo.isBoundaryEdge(topo.edgeBetween(v, r[r.length - 1])), "ring of boundary vertex " + v + " ends on the boundary");
            }
        }
    }

    @Test
    void tetrahedronIsClosedAndManifold() {
        Mesh m = TestMeshes.tetrahedron();
        MeshTopology topo = MeshTopology.of(m);
        assertEquals(6, topo.edgeCount());
        assertTrue(topo.boundaryLoops().isEmpty());
        for (int v = 0; v < 4; v++) {
            assertTrue(topo.isManifoldVertex(v));
            assertFalse(topo.isBoundaryVertex(v));
            assertEquals(3, topo.degree(v));
            assertEquals(1, topo.fanCount(v));
        }
        for (int c = 0; c < 12; c++) {
            int o = topo.twin(c);
            assertEquals(c, topo.twin(o), "twin is an involution");
            assertEquals(topo.cornerVertex(MeshTopology.nextCorner(c)), topo.cornerVertex(o), "twin runs the other way");
            assertEquals(c, MeshTopology.prevCorner(MeshTopology.nextCorner(c)));
        }
        assertOrderedRings(m, topo, true);
    }

    @Test
    void gridHasOneBoundaryLoopAndOrderedRings() {
        int n = 6;
        Mesh m = TestMeshes.grid(n);
        MeshTopology topo = MeshTopology.of(m);
        // Euler for a disc: V − E + F = 1.
        assertEquals(1, m.vertexCount() - topo.edgeCount() + m.triangleCount());
        List<int[]> loops = topo.boundaryLoops();
        assertEquals(1, loops.size());
        assertEquals(4 * (n - 1), loops.get(0).length);
        assertEquals(0, loops.get(0)[0], "loops start at their smallest vertex");
        // Oriented like the triangles (counter-clockwise from +z): from vertex 0 along the bottom row.
        assertEquals(1, loops.get(0)[1]);
        assertOrderedRings(m, topo, true);
        for (int v = 0; v < m.vertexCount(); v++) {
            int i = v % n, j = v / n;
            boolean onBoundary = i == 0 || j == 0 || i == n - 1 || j == n - 1;
            assertEquals(onBoundary, topo.isBoundaryVertex(v), "vertex " + v);
            assertTrue(topo.isManifoldVertex(v));
        }
    }

    @Test
    void edgeBetweenAgreesWithBruteForce() {
        Mesh m = TestMeshes.grid(5);
        MeshTopology topo = MeshTopology.of(m);
        for (int u = 0; u < m.vertexCount(); u++) {
            for (int w = 0; w < m.vertexCount(); w++) {
                int expected = -1;
                for (int e = 0; e < topo.edgeCount(); e++) {
                    if ((topo.edgeA(e) == u && topo.edgeB(e) == w) || (topo.edgeA(e) == w && topo.edgeB(e) == u)) expected = e;
                }
                assertEquals(expected, topo.edgeBetween(u, w), "edge " + u + "-" + w);
            }
        }
    }

    @Test
    void triangleEdgesAndEdgeTrianglesAgree() {
        Mesh m = TestMeshes.octahedron();
        MeshTopology topo = MeshTopology.of(m);
        assertEquals(12, topo.edgeCount());
        for (int t = 0; t < m.triangleCount(); t++) {
            for (int c = 0; c < 3; c++) {
                int e = topo.triangleEdge(t, c);
                int a = m.vertex(t, c), b = m.vertex(t, (c + 1) % 3);
                assertEquals(Math.min(a, b), topo.edgeA(e));
                assertEquals(Math.max(a, b), topo.edgeB(e));
                assertTrue(topo.edgeTriangle(e, 0) == t || topo.edgeTriangle(e, 1) == t);
            }
        }
    }

    @Test
    void bowTieVertexHasTwoFansAndIsNotManifold() {
        MeshTopology topo = MeshTopology.of(TestMeshes.bowTie());
        assertEquals(2, topo.fanCount(0));
        assertFalse(topo.isManifoldVertex(0));
        assertTrue(topo.isBoundaryVertex(0));
        assertThrows(IllegalStateException.class, () -> topo.orderedRing(0));
        assertEquals(4, topo.degree(0));
        assertTrue(topo.isManifoldVertex(1));
        assertEquals(2, topo.boundaryLoops().size(), "one triangle loop on each side of the pinch");
    }

    @Test
    void degenerateTrianglesTakeNoPart() {
        double[] x = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        MeshTopology topo = MeshTopology.of(new int[] {0, 1, 2, 1, 1, 2}, 3);
        assertTrue(topo.isDegenerate(1));
        assertFalse(topo.isDegenerate(0));
        assertEquals(-1, topo.triangleEdge(1, 0));
        assertEquals(3, topo.edgeCount());
        assertArrayEquals(new int[] {0}, topo.vertexTriangles(1));
        assertEquals(3, x.length / 3);
    }

    @Test
    void nonManifoldEdgeMakesVerticesNonManifold() {
        // Three triangles on edge 0-1.
        MeshTopology topo = MeshTopology.of(new int[] {0, 1, 2, 1, 0, 3, 0, 1, 4}, 5);
        int e = topo.edgeBetween(0, 1);
        assertEquals(3, topo.edgeTriangleCount(e));
        assertEquals(2, topo.edgeTriangle(e, 2));
        assertEquals(-1, topo.twin(0));
        assertFalse(topo.isManifoldVertex(0));
        assertTrue(topo.isManifoldVertex(2));
    }

    @Test
    void orderedRingsSurviveInconsistentOrientation() {
        Mesh m = TestMeshes.flipped(TestMeshes.grid(5), 7, 12);
        MeshTopology topo = MeshTopology.of(m);
        for (int v = 0; v < m.vertexCount(); v++) assertTrue(topo.isManifoldVertex(v), "vertex " + v);
        assertOrderedRings(m, topo, false);
    }

    @Test
    void headIsManifoldWithFourLoopsAndOneComponent() {
        Mesh head = EmbeddedData.genericHead();
        MeshTopology topo = MeshTopology.of(head);
        int nonManifold = 0;
        for (int v = 0; v < head.vertexCount(); v++) if (!topo.isManifoldVertex(v)) nonManifold++;
        assertEquals(0, nonManifold, "a clean MakeHuman head: every vertex one fan, no unreferenced vertex");
        assertEquals(4, topo.boundaryLoops().size(), "neck, mouth, two eyes");
        assertEquals(1, ConnectedComponents.ofTriangles(topo).count());
        // Euler: a sphere with 4 holes, V − E + F = 2 − 4.
        assertEquals(-2, head.vertexCount() - topo.edgeCount() + head.triangleCount());
        assertOrderedRings(head, topo, true);
        Set<Integer> onLoops = new HashSet<>();
        for (int[] loop : topo.boundaryLoops()) {
            for (int i = 0; i < loop.length; i++) {
                onLoops.add(loop[i]);
                assertTrue(topo.isBoundaryEdge(topo.edgeBetween(loop[i], loop[(i + 1) % loop.length])), "consecutive loop vertices share a boundary edge");
            }
        }
        for (int v = 0; v < head.vertexCount(); v++) assertEquals(onLoops.contains(v), topo.isBoundaryVertex(v));
    }

    @Test
    void largeRandomSoupBuildsConsistently() {
        // A shuffled triangle soup over few vertices has many non-manifold edges: the hash must still count exactly.
        Random rnd = new Random(7);
        int nv = 300, nf = 20000;
        int[] t = new int[3 * nf];
        for (int i = 0; i < t.length; i++) t[i] = rnd.nextInt(nv);
        MeshTopology topo = MeshTopology.of(t, nv);
        long sum = 0;
        for (int e = 0; e < topo.edgeCount(); e++) sum += topo.edgeTriangleCount(e);
        int nonDegenerate = 0;
        for (int f = 0; f < nf; f++) if (!topo.isDegenerate(f)) nonDegenerate++;
        assertEquals(3L * nonDegenerate, sum, "every corner of a non-degenerate triangle lies on exactly one edge");
        Set<Long> pairs = new HashSet<>();
        for (int f = 0; f < nf; f++) {
            if (topo.isDegenerate(f)) continue;
            for (int c = 0; c < 3; c++) {
                int a = t[3 * f + c], b = t[3 * f + (c + 1) % 3];
                pairs.add((long) Math.min(a, b) * nv + Math.max(a, b));
            }
        }
        assertEquals(pairs.size(), topo.edgeCount());
    }
}
