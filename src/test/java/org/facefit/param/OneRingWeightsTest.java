package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.mesh.Mesh;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;
import org.junit.jupiter.api.Test;

/** The three weight kinds of {@code mapping.parameterization} (Floater 1997, Floater 2003, Tutte). */
class OneRingWeightsTest {
    /** Linear reproduction of a single row / a whole flattening: round-off only. */
    static final double TOL_LINEAR = 1e-9;
    /** Normalised weights sum to one: round-off only. */
    static final double TOL_SUM = 1e-12;
    /**
     * Uniform weights on the grid jittered by 0.6 cells move a row's centroid away from its vertex by
     * a sizeable fraction of a cell (1/20 of the unit square): at least this far for some row (an
     * independent bound: the jitter is ±0.3 cells, the mean of the neighbours' jitter is smaller).
     */
    static final double MIN_UNIFORM_ERROR = 0.01 / 20;
    static final double[] AFFINE = {0.7, -0.3, 0.2, 0.25, 1.1, -0.4};

    private static int[] interior(Mesh m) {
        MeshRegion all = MeshRegion.all(m);
        boolean[] onB = new boolean[m.vertexCount()];
        for (int[] l : all.boundaryLoops()) for (int v : l) onB[v] = true;
        return java.util.Arrays.stream(all.vertices()).filter(v -> !onB[v]).toArray();
    }

    /** Largest distance between a row's vertex and the λ-combination of its neighbours, in the plane. */
    private static double rowReproductionError(WeightKind kind, Mesh m, int[] rows) {
        OneRingWeights w = kind.create(m.positions(), m.triangles(), m.vertexCount(), rows);
        assertEquals(kind, w.kind());
        double[] p = m.positions();
        double worst = 0;
        for (int r = 0; r < w.rowCount(); r++) {
            double x = 0, y = 0, sum = 0;
            for (int q = w.rowStart(r); q < w.rowStart(r + 1); q++) {
                double l = w.lambda(r, q);
                assertTrue(l > 0, kind + ": weight of row " + r + " not positive: " + l);
                sum += l;
                x += l * p[3 * w.neighbor(q)];
                y += l * p[3 * w.neighbor(q) + 1];
            }
            assertEquals(1, sum, TOL_SUM);
            int v = w.rowVertex(r);
            worst = Math.max(worst, Math.hypot(x - p[3 * v], y - p[3 * v + 1]));
        }
        return worst;
    }

    @Test
    void shapePreservingAndMeanValueReproduceTheCentreOnAPlanarMeshUniformDoesNot() {
        Mesh m = TestMeshes.grid(21, 0.6, 0, 7);
        int[] rows = interior(m);
        assertTrue(rowReproductionError(WeightKind.SHAPE_PRESERVING, m, rows) < TOL_LINEAR);
        assertTrue(rowReproductionError(WeightKind.MEAN_VALUE, m, rows) < TOL_LINEAR);
        double uniform = rowReproductionError(WeightKind.UNIFORM, m, rows);
        assertTrue(uniform > MIN_UNIFORM_ERROR, "uniform weights reproduced the irregular grid: " + uniform);
        // on a regular grid (jitter 0, every interior vertex the centre of its symmetric hexagon-like ring)
        // the uniform weights are exact as well
        Mesh regular = TestMeshes.grid(21, 0, 0, 7);
        assertTrue(rowReproductionError(WeightKind.UNIFORM, regular, interior(regular)) < TOL_LINEAR);
    }

    @Test
    void flatteningsReproduceLinearFunctionsExceptUniform() {
        Mesh m = TestMeshes.grid(21, 0.6, 0, 1);
        MeshRegion region = MeshRegion.all(m);
        int[] outer = region.outerLoop(m.positions());
        for (WeightKind kind : WeightKind.values()) {
            Parameterizer p = new Parameterizer().weights(kind);
            p.precompute(m.positions(), region, outer);
            double[] uv = new double[2 * m.vertexCount()];
            p.solve(TestMeshes.linear(m.positions(), outer, AFFINE), uv);
            double[] expect = TestMeshes.linear(m.positions(), region.vertices(), AFFINE);
            double worst = 0;
            int[] vs = region.vertices();
            for (int k = 0; k < vs.length; k++) worst = Math.max(worst, Math.hypot(expect[2 * k] - uv[2 * vs[k]], expect[2 * k + 1] - uv[2 * vs[k] + 1]));
            if (kind == WeightKind.UNIFORM) assertTrue(worst > MIN_UNIFORM_ERROR, "uniform flattening reproduced the affine map: " + worst);
            else assertTrue(worst < TOL_LINEAR, kind + ": " + worst);
        }
    }

    @Test
    void shapePreservingWeightsAreConvexOnTheCurvedHead() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        boolean[] onB = new boolean[head.vertexCount()];
        for (int[] l : face.boundaryLoops()) for (int v : l) onB[v] = true;
        int[] rows = java.util.Arrays.stream(face.vertices()).filter(v -> !onB[v]).toArray();
        OneRingWeights w = WeightKind.SHAPE_PRESERVING.create(head.positions(), face.triangles(), head.vertexCount(), rows);
        OneRingWeights mv = new MeanValueWeights(head.positions(), face.triangles(), head.vertexCount(), rows);
        double differ = 0;
        for (int r = 0; r < w.rowCount(); r++) {
            double sum = 0;
            for (int q = w.rowStart(r); q < w.rowStart(r + 1); q++) {
                assertTrue(w.weight(q) > 0, "row " + r);
                sum += w.lambda(r, q);
                differ = Math.max(differ, Math.abs(w.lambda(r, q) - mv.lambda(r, q)));
            }
            assertEquals(1, sum, TOL_SUM);
        }
        assertTrue(differ > 1e-3, "shape-preserving weights equal to mean value ones: " + differ);
    }

    @Test
    void convexBoundaryGivesNoFlipForEveryKind() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        int[] outer = face.outerLoop(head.positions());
        for (WeightKind kind : WeightKind.values()) {
            Parameterizer par = new Parameterizer().weights(kind);
            par.precompute(head.positions(), face, outer);
            double[] uv = new double[2 * head.vertexCount()];
            par.solve(BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5), uv);
            MappingQuality q = MappingQualityMeter.measure(head.positions(), face.triangles(), uv, new int[0], new double[0], 512, 512);
            assertEquals(0, q.flippedTriangles(), kind + ": " + q.summary());
            assertEquals(0, q.degenerateTriangles(), kind + ": " + q.summary());
        }
    }

    @Test
    void projectNamesRoundTrip() {
        for (WeightKind k : WeightKind.values()) assertEquals(k, WeightKind.ofProjectName(k.projectName()));
        for (String n : org.facefit.project.MappingOptions.PARAMETERIZATIONS) assertEquals(n, WeightKind.ofProjectName(n).projectName());
    }
}
