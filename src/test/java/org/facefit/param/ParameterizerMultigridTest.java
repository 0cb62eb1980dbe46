package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.linalg.MultigridSolver;
import org.facefit.mesh.Mesh;
import org.junit.jupiter.api.Test;

class ParameterizerMultigridTest {
    /** The multigrid solve (default relative residual) against the direct one, in UV units (region ≈ unit size). */
    static final double TOL_DIRECT = 1e-9;

    private static Parameterizer multigrid() {
        return new Parameterizer().solver(SolverKind.MULTIGRID, MultigridSolver.DEFAULT_TOLERANCE);
    }

    @Test
    void reproducesLinearFunctionsAroundAFreeHole() {
        Mesh m = TestMeshes.grid(41, 0.5, 10, 3);
        MeshRegion region = MeshRegion.all(m);
        int[] outer = region.outerLoop(m.positions());
        Parameterizer p = multigrid();
        p.precompute(m.positions(), region, outer);
        double[] uv = new double[2 * m.vertexCount()];
        p.solve(TestMeshes.linear(m.positions(), outer, ParameterizerTest.AFFINE), uv);
        assertEquals(SolverKind.MULTIGRID, p.solverInUse());
        assertFalse(p.lastSolve().direct());
        double[] expect = TestMeshes.linear(m.positions(), region.vertices(), ParameterizerTest.AFFINE);
        int[] vs = region.vertices();
        for (int k = 0; k < vs.length; k++) {
            assertEquals(expect[2 * k], uv[2 * vs[k]], ParameterizerTest.TOL_LINEAR, "u at " + vs[k]);
            assertEquals(expect[2 * k + 1], uv[2 * vs[k] + 1], ParameterizerTest.TOL_LINEAR, "v at " + vs[k]);
        }
    }

    @Test
    void matchesTheDirectSolveOnTheHeadAndAfterADrag() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        int[] outer = face.outerLoop(head.positions());
        double[] circle = BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5);
        Parameterizer mg = multigrid();
        mg.precompute(head.positions(), face, outer);
        assertEquals(0, mg.lastPrecomputeTimes().orderingMs());
        double[] uv = new double[2 * head.vertexCount()];
        mg.solve(circle, uv);
        assertTrue(mg.lastSolve().relativeResidual() <= 2 * MultigridSolver.DEFAULT_TOLERANCE, mg.lastSolve().toString());
        assertClose(direct(head.positions(), face, outer, circle), uv, face);
        double[] p = head.positions().clone();
        for (int v = 0; v < head.vertexCount(); v++) {
            double dx = p[3 * v] - 0.4, dy = p[3 * v + 1] - 7.0;
            p[3 * v + 2] += 0.08 * Math.exp(-(dx * dx + dy * dy) / 0.05);
        }
        mg.updateGeometry(p);
        double[] dragged = new double[2 * head.vertexCount()];
        mg.solve(circle, dragged);
        double[] fresh = direct(p, face, outer, circle);
        assertClose(fresh, dragged, face);
        mg.commit();
        assertFalse(mg.isDirty());
        mg.solve(circle, dragged);
        assertClose(fresh, dragged, face);
    }

    private static double[] direct(double[] positions, MeshRegion region, int[] outer, double[] circle) {
        Parameterizer d = new Parameterizer();
        d.precompute(positions, region, outer);
        double[] uv = new double[positions.length / 3 * 2];
        d.solve(circle, uv);
        return uv;
    }

    private static void assertClose(double[] expect, double[] uv, MeshRegion region) {
        double worst = 0;
        for (int v : region.vertices()) worst = Math.max(worst, Math.hypot(uv[2 * v] - expect[2 * v], uv[2 * v + 1] - expect[2 * v + 1]));
        assertTrue(worst <= TOL_DIRECT, "max |uv − uv_direct| " + worst);
    }
}
