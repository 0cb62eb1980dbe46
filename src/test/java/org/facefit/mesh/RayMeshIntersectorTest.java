package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.facefit.data.EmbeddedData;
import org.joml.Intersectiond;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** The BVH against brute force over all triangles, with JOML's routines as the independent reference. */
class RayMeshIntersectorTest {
    /** Hit distances of two ray–triangle implementations agree to round-off (head ~2 dm across). */
    static final double TOL_DISTANCE = 1e-9;
    /** JOML's ray–triangle epsilon (parallel rays). */
    static final double JOML_EPSILON = 1e-12;

    /** Brute-force nearest hit distance with JOML's two-sided Möller–Trumbore, or +∞. */
    static double bruteForceHit(Mesh m, Vector3d o, Vector3d d) {
        double best = Double.POSITIVE_INFINITY;
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.vertex(t, 0), b = m.vertex(t, 1), c = m.vertex(t, 2);
            double s = Intersectiond.intersectRayTriangle(o.x, o.y, o.z, d.x, d.y, d.z,
                    m.x(a), m.y(a), m.z(a), m.x(b), m.y(b), m.z(b), m.x(c), m.y(c), m.z(c), JOML_EPSILON);
            if (s >= 0 && s < best) best = s;
        }
        return best;
    }

    static double bruteForceClosest(Mesh m, Vector3d p) {
        double best = Double.POSITIVE_INFINITY;
        Vector3d q = new Vector3d();
        for (int t = 0; t < m.triangleCount(); t++) {
            int a = m.vertex(t, 0), b = m.vertex(t, 1), c = m.vertex(t, 2);
            Intersectiond.findClosestPointOnTriangle(m.x(a), m.y(a), m.z(a), m.x(b), m.y(b), m.z(b), m.x(c), m.y(c), m.z(c), p.x, p.y, p.z, q);
            best = Math.min(best, q.distance(p));
        }
        return best;
    }

    private static Vector3d randomPointNear(Random rnd, Bounds b, double margin) {
        double[] c = b.centre();
        return new Vector3d(c[0] + (rnd.nextDouble() - 0.5) * (b.sizeX() + margin),
                c[1] + (rnd.nextDouble() - 0.5) * (b.sizeY() + margin),
                c[2] + (rnd.nextDouble() - 0.5) * (b.sizeZ() + margin));
    }

    private static void assertRaysMatch(Mesh head, RayMeshIntersector bvh, long seed, int rays) {
        Random rnd = new Random(seed);
        Bounds b = Bounds.of(head);
        int hits = 0;
        for (int i = 0; i < rays; i++) {
            Vector3d o = randomPointNear(rnd, b, b.diagonal());
            // Aim at a random point inside the box so that most rays hit.
            Vector3d d = randomPointNear(rnd, b, 0).sub(o).normalize();
            double expected = bruteForceHit(head, o, d);
            RayMeshIntersector.Hit h = bvh.closestHit(o, d);
            if (expected == Double.POSITIVE_INFINITY) {
                assertNull(h, "ray " + i + " misses in brute force");
                continue;
            }
            hits++;
            assertNotNull(h, "ray " + i + " hits in brute force at " + expected);
            assertEquals(expected, h.distance(), TOL_DISTANCE, "ray " + i);
            // The point is on the ray and equals the barycentric combination of the hit triangle.
            Vector3d p = new Vector3d(d).mul(h.distance()).add(o);
            assertEquals(0, p.distance(h.x(), h.y(), h.z()), TOL_DISTANCE);
            int t = h.triangle();
            for (int k = 0; k < 3; k++) {
                double bary = h.w() * head.positions()[3 * head.vertex(t, 0) + k] + h.u() * head.positions()[3 * head.vertex(t, 1) + k]
                        + h.v() * head.positions()[3 * head.vertex(t, 2) + k];
                assertEquals(k == 0 ? h.x() : k == 1 ? h.y() : h.z(), bary, TOL_DISTANCE);
            }
            assertTrue(h.u() >= 0 && h.v() >= 0 && h.w() >= -TOL_DISTANCE);
        }
        assertTrue(hits > rays / 4, "the test rays mostly hit the head: " + hits + " of " + rays);
    }

    @Test
    void raysAgreeWithBruteForceOnTheHead() {
        Mesh head = EmbeddedData.genericHead();
        assertRaysMatch(head, RayMeshIntersector.precompute(head), 1, 300);
    }

    @Test
    void closestPointsAgreeWithBruteForce() {
        Mesh head = EmbeddedData.genericHead();
        RayMeshIntersector bvh = RayMeshIntersector.precompute(head);
        Random rnd = new Random(2);
        Bounds b = Bounds.of(head);
        for (int i = 0; i < 200; i++) {
            Vector3d p = randomPointNear(rnd, b, 0.5 * b.diagonal());
            RayMeshIntersector.Hit h = bvh.closestPoint(p);
            assertEquals(bruteForceClosest(head, p), h.distance(), TOL_DISTANCE, "point " + i);
            assertEquals(h.distance(), p.distance(h.x(), h.y(), h.z()), TOL_DISTANCE);
        }
    }

    @Test
    void refitFollowsDeformedPositions() {
        Mesh head = EmbeddedData.genericHead();
        RayMeshIntersector bvh = RayMeshIntersector.precompute(head);
        double[] x = head.positions();
        Random rnd = new Random(3);
        for (int i = 0; i < x.length; i++) x[i] = 1.3 * x[i] + 0.01 * rnd.nextGaussian();
        head.markPositionsChanged();
        assertTrue(bvh.isStale());
        bvh.refit();
        assertTrue(!bvh.isStale());
        assertRaysMatch(head, bvh, 4, 150);
    }

    @Test
    void tetrahedronFromInsideHitsTheFarSide() {
        Mesh tet = TestMeshes.tetrahedron();
        RayMeshIntersector bvh = RayMeshIntersector.precompute(tet);
        // From the centre, inside a closed surface, every direction hits (the back side of) a face.
        RayMeshIntersector.Hit h = bvh.closestHit(0, 0, 0, 1, 0.1, 0.2);
        assertNotNull(h);
        assertEquals(bruteForceHit(tet, new Vector3d(), new Vector3d(1, 0.1, 0.2).normalize()), h.distance(), TOL_DISTANCE);
        assertNull(bvh.closestHit(5, 5, 5, 1, 1, 1), "pointing away from the mesh");
        assertNull(bvh.closestHit(0, 0, 0, 0, 0, 0), "no direction");
        // The closest point to a vertex is the vertex.
        RayMeshIntersector.Hit c = bvh.closestPoint(1, 1, 1);
        assertEquals(0, c.distance(), TOL_DISTANCE);
    }

    @Test
    void subdividedHeadStillAgrees() {
        Mesh fine = Subdivision.loop(EmbeddedData.genericHead(), 1);
        RayMeshIntersector bvh = RayMeshIntersector.precompute(fine);
        assertRaysMatch(fine, bvh, 5, 20);
    }
}
