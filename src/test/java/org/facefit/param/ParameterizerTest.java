package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;
import org.junit.jupiter.api.Test;

class ParameterizerTest {
    /** Mean value coordinates reproduce linear functions exactly; what remains is solver round-off. */
    static final double TOL_LINEAR = 1e-9;
    /** Iterative re-flatten (relative residual 1e-10) against a fresh factorization, in UV units (region ≈ unit size). */
    static final double TOL_ITERATIVE = 1e-7;
    static final double[] AFFINE = {0.7, -0.3, 0.2, 0.25, 1.1, -0.4};

    private static void assertLinear(Mesh m, MeshRegion region, Parameterizer.OrderingKind kind) {
        int[] outer = region.outerLoop(m.positions());
        Parameterizer p = new Parameterizer(kind);
        p.precompute(m.positions(), region, outer);
        double[] uv = new double[2 * m.vertexCount()];
        p.solve(TestMeshes.linear(m.positions(), outer, AFFINE), uv);
        double[] expect = TestMeshes.linear(m.positions(), region.vertices(), AFFINE);
        int[] vs = region.vertices();
        for (int k = 0; k < vs.length; k++) {
            assertEquals(expect[2 * k], uv[2 * vs[k]], TOL_LINEAR, kind + " u at " + vs[k]);
            assertEquals(expect[2 * k + 1], uv[2 * vs[k] + 1], TOL_LINEAR, kind + " v at " + vs[k]);
        }
    }

    @Test
    void reproducesLinearFunctionsOnAPlanarMeshUnderEveryOrdering() {
        Mesh m = TestMeshes.grid(21, 0.6, 0, 1);
        for (Parameterizer.OrderingKind k : Parameterizer.OrderingKind.values()) assertLinear(m, MeshRegion.all(m), k);
    }

    @Test
    void reproducesLinearFunctionsAroundAFreeHole() {
        // the hole's loop is not constrained: it is closed by a virtual vertex at its centroid
        Mesh m = TestMeshes.grid(21, 0.5, 6, 2);
        MeshRegion region = MeshRegion.all(m);
        assertEquals(2, region.boundaryLoops().size());
        assertLinear(m, region, Parameterizer.OrderingKind.NESTED_DISSECTION);
    }

    @Test
    void constrainedHoleAndInteriorPointAreMetExactly() {
        Mesh m = TestMeshes.grid(21, 0.5, 6, 3);
        MeshRegion region = MeshRegion.all(m);
        int[] outer = region.boundaryLoops().get(0), hole = region.boundaryLoops().get(1);
        int feature = 3 * 21 + 3;
        int[] c = new int[outer.length + hole.length + 1];
        System.arraycopy(outer, 0, c, 0, outer.length);
        System.arraycopy(hole, 0, c, outer.length, hole.length);
        c[c.length - 1] = feature;
        Parameterizer p = new Parameterizer();
        p.precompute(m.positions(), region, c);
        assertTrue(p.filledLoops().isEmpty());
        double[] cuv = TestMeshes.linear(m.positions(), c, AFFINE);
        double[] uv = new double[2 * m.vertexCount()];
        p.solve(cuv, uv);
        double[] expect = TestMeshes.linear(m.positions(), region.vertices(), AFFINE);
        int[] vs = region.vertices();
        for (int k = 0; k < vs.length; k++) assertEquals(expect[2 * k], uv[2 * vs[k]], TOL_LINEAR);
        // move the feature point: it lands exactly where asked, the rest stays an embedding
        cuv[cuv.length - 2] += 0.02;
        p.solve(cuv, uv);
        assertEquals(cuv[cuv.length - 2], uv[2 * feature], 0.0);
        MappingQuality q = MappingQualityMeter.measure(m.positions(), m.triangles(), uv, new int[0], new double[0], 512, 512);
        assertEquals(0, q.flippedTriangles());
    }

    @Test
    void flattensAPlanarMeshToItselfUpToASimilarity() {
        Mesh flat = TestMeshes.grid(17, 0.7, 0, 4);
        // the same mesh placed on a tilted plane in 3D, scaled by 1.7
        double[] p = flat.positions().clone();
        double ca = Math.cos(0.6), sa = Math.sin(0.6), cb = Math.cos(-0.9), sb = Math.sin(-0.9);
        for (int v = 0; v < flat.vertexCount(); v++) {
            double x = p[3 * v] * 1.7, y = p[3 * v + 1] * 1.7;
            double x1 = ca * x, z1 = sa * x; // rotate about y
            double y2 = cb * y - sb * z1, z2 = sb * y + cb * z1; // then about x
            p[3 * v] = x1 + 3;
            p[3 * v + 1] = y2 - 1;
            p[3 * v + 2] = z2 + 0.5;
        }
        Mesh m = Mesh.of(p, flat.triangles());
        MeshRegion region = MeshRegion.all(m);
        int[] outer = region.outerLoop(p);
        // boundary: the original planar boundary under a similarity (rotation 0.4, scale 0.5)
        double cs = 0.5 * Math.cos(0.4), sn = 0.5 * Math.sin(0.4);
        double[] sim = {cs, -sn, 0.1, sn, cs, 0.2};
        Parameterizer par = new Parameterizer();
        par.precompute(p, region, outer);
        double[] uv = new double[2 * m.vertexCount()];
        par.solve(TestMeshes.linear(flat.positions(), outer, sim), uv);
        double[] expect = TestMeshes.linear(flat.positions(), region.vertices(), sim);
        int[] vs = region.vertices();
        for (int k = 0; k < vs.length; k++) {
            assertEquals(expect[2 * k], uv[2 * vs[k]], TOL_LINEAR);
            assertEquals(expect[2 * k + 1], uv[2 * vs[k] + 1], TOL_LINEAR);
        }
    }

    @Test
    void convexBoundaryGivesNoFlipOnPerturbedGrids() {
        for (long seed = 10; seed < 15; seed++) {
            Mesh g = TestMeshes.grid(25, 0.9, 0, seed);
            // lift it into a wavy 3D surface
            double[] p = g.positions().clone();
            for (int v = 0; v < g.vertexCount(); v++) p[3 * v + 2] = 0.3 * Math.sin(5 * p[3 * v]) * Math.cos(4 * p[3 * v + 1]);
            Mesh m = Mesh.of(p, g.triangles());
            MeshRegion region = MeshRegion.all(m);
            int[] outer = region.outerLoop(p);
            Parameterizer par = new Parameterizer();
            par.precompute(p, region, outer);
            double[] uv = new double[2 * m.vertexCount()];
            par.solve(BoundaryMapping.toCircle(p, outer, 0.5, 0.5, 0.5), uv);
            MappingQuality q = MappingQualityMeter.measure(p, m.triangles(), uv, new int[0], new double[0], 512, 512);
            assertEquals(0, q.flippedTriangles(), "seed " + seed);
            assertEquals(0, q.degenerateTriangles(), "seed " + seed);
        }
    }

    @Test
    void headFaceFlattensWithoutFlipsAndHolesStayOpen() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        assertEquals(4, face.boundaryLoops().size(), "face border, mouth and two eyes");
        int[] outer = face.outerLoop(head.positions());
        Parameterizer par = new Parameterizer();
        par.precompute(head.positions(), face, outer);
        assertEquals(3, par.filledLoops().size());
        double[] uv = new double[2 * head.vertexCount()];
        par.solve(BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5), uv);
        MappingQuality q = MappingQualityMeter.measure(head.positions(), face.triangles(), uv, new int[0], new double[0], 512, 512);
        assertEquals(0, q.flippedTriangles(), q.summary());
        assertEquals(0, q.degenerateTriangles(), q.summary());
        assertTrue(q.stretchL2() >= 1 && q.stretchL2() < 3, q.summary());
    }

    @Test
    void iterativeReflattenMatchesAFreshFactorization() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        int[] outer = face.outerLoop(head.positions());
        Parameterizer par = new Parameterizer();
        par.precompute(head.positions(), face, outer);
        double[] circle = BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5);
        double[] uv = new double[2 * head.vertexCount()];
        par.solve(circle, uv);
        // a small smooth bump on the cheek, as a template drag would make
        double[] p = head.positions().clone();
        for (int v = 0; v < head.vertexCount(); v++) {
            double dx = p[3 * v] - 0.4, dy = p[3 * v + 1] - 7.0;
            p[3 * v + 2] += 0.08 * Math.exp(-(dx * dx + dy * dy) / 0.05);
        }
        par.updateGeometry(p);
        assertTrue(par.isDirty());
        double[] uvIter = new double[2 * head.vertexCount()];
        par.solve(circle, uvIter);
        assertFalse(par.lastSolve().direct(), "should converge iteratively: " + par.lastSolve());
        assertTrue(par.lastSolve().relativeResidual() <= par.tolerance());
        Parameterizer fresh = new Parameterizer();
        fresh.precompute(p, face, outer);
        double[] uvFresh = new double[2 * head.vertexCount()];
        fresh.solve(circle, uvFresh);
        double maxDiff = 0, maxMove = 0;
        for (int v : face.vertices()) {
            maxDiff = Math.max(maxDiff, Math.hypot(uvIter[2 * v] - uvFresh[2 * v], uvIter[2 * v + 1] - uvFresh[2 * v + 1]));
            maxMove = Math.max(maxMove, Math.hypot(uv[2 * v] - uvFresh[2 * v], uv[2 * v + 1] - uvFresh[2 * v + 1]));
        }
        assertTrue(maxDiff < TOL_ITERATIVE, "iterative vs fresh " + maxDiff);
        assertTrue(maxMove > 100 * TOL_ITERATIVE, "the deformation must change the flattening, moved " + maxMove);
        par.commit();
        assertFalse(par.isDirty());
        double[] uvCommitted = new double[2 * head.vertexCount()];
        par.solve(circle, uvCommitted);
        for (int v : face.vertices()) assertEquals(uvFresh[2 * v], uvCommitted[2 * v], TOL_LINEAR);
    }

    @Test
    void floodFillStopsAtTheContour() {
        Mesh g = TestMeshes.grid(11, 0, 0, 5);
        org.facefit.mesh.MeshTopology topo = org.facefit.mesh.MeshTopology.of(g);
        // the square contour of grid cells 2..7
        List<Integer> c = new ArrayList<>();
        for (int x = 2; x < 7; x++) c.add(2 * 11 + x);
        for (int y = 2; y < 7; y++) c.add(y * 11 + 7);
        for (int x = 7; x > 2; x--) c.add(7 * 11 + x);
        for (int y = 7; y > 2; y--) c.add(y * 11 + 2);
        int[] contour = c.stream().mapToInt(Integer::intValue).toArray();
        int seed = 2 * (4 * 10 + 4); // a triangle of cell (4, 4)
        MeshRegion inside = MeshRegion.floodFill(g, topo, List.of(contour), seed);
        assertEquals(2 * 5 * 5, inside.triangleIds().length);
        assertEquals(1, inside.boundaryLoops().size());
        assertEquals(contour.length, inside.boundaryLoops().get(0).length);
    }
}
