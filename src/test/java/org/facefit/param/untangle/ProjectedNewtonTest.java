package org.facefit.param.untangle;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class ProjectedNewtonTest {
    /** Jacobi eigen-decomposition: reconstruction and orthonormality, relative to the matrix's size. */
    static final double TOL_EIGEN = 1e-12;

    @Test
    void eigen4ReconstructsSymmetricMatrices() {
        Random r = new Random(7);
        for (int trial = 0; trial < 50; trial++) {
            double[] m = new double[16];
            for (int i = 0; i < 4; i++) for (int j = i; j < 4; j++) { m[4 * i + j] = r.nextGaussian() * (trial % 5 + 1); m[4 * j + i] = m[4 * i + j]; }
            double[] vals = new double[4], vecs = new double[16];
            Eigen4.symmetric(m, vals, vecs);
            double scale = 0;
            for (double v : m) scale = Math.max(scale, Math.abs(v));
            for (int i = 0; i < 4; i++) for (int j = 0; j < 4; j++) {
                double rec = 0, dot = 0;
                for (int k = 0; k < 4; k++) { rec += vecs[4 * i + k] * vals[k] * vecs[4 * j + k]; dot += vecs[4 * k + i] * vecs[4 * k + j]; }
                assertEquals(m[4 * i + j], rec, TOL_EIGEN * scale, "V Λ Vᵀ entry " + i + "," + j);
                assertEquals(i == j ? 1 : 0, dot, TOL_EIGEN, "VᵀV entry " + i + "," + j);
            }
        }
    }

    @Test
    void positiveDefiniteCheckAgreesWithEigenvalues() {
        Random r = new Random(11);
        double[] l = new double[16], vals = new double[4], vecs = new double[16];
        for (int trial = 0; trial < 200; trial++) {
            double[] m = new double[16];
            for (int i = 0; i < 4; i++) for (int j = i; j < 4; j++) { m[4 * i + j] = r.nextGaussian(); m[4 * j + i] = m[4 * i + j]; }
            for (int i = 0; i < 4; i++) m[5 * i] += 1.5;
            Eigen4.symmetric(m, vals, vecs);
            double min = Math.min(Math.min(vals[0], vals[1]), Math.min(vals[2], vals[3]));
            if (Math.abs(min) < 1e-6) continue; // too close to call
            assertEquals(min > 0, ProjectedNewton.positiveDefinite(m, l), "trial " + trial + " smallest eigenvalue " + min);
        }
    }

    /** The folded grid of {@link UntanglerTest}: both minimisers end fold-free, Newton in far fewer inner iterations. */
    @Test
    void newtonAndLbfgsBothUntangleTheFoldedGridNewtonInFewerIterations() {
        int n = 9;
        double[] p = UntanglerTest.gridPositions(n);
        int[] t = UntanglerTest.gridTriangles(n);
        boolean[] pin = UntanglerTest.borderPinned(n);
        Untangler u = Untangler.precompute(p, t, pin);
        Untangler.Result[] res = new Untangler.Result[2];
        double[][] out = new double[2][];
        Untangler.Config[] cfgs = {Untangler.LBFGS, Untangler.NEWTON};
        for (int k = 0; k < 2; k++) {
            double[] uv = UntanglerTest.uvOf(p);
            int moved = 3 * n + 3;
            uv[2 * moved] += 0.33;
            uv[2 * moved + 1] += 0.21;
            res[k] = u.solve(uv, cfgs[k]);
            out[k] = uv;
            assertTrue(res[k].foldFree(), cfgs[k].method() + " " + res[k]);
            assertTrue(res[k].badBefore() > 0, "the test's map must start folded");
            for (int v = 0; v < pin.length; v++) if (pin[v]) assertEquals(p[3 * v], uv[2 * v], 0.0, "pinned vertex moved");
        }
        assertTrue(res[1].lbfgsIterations() < res[0].lbfgsIterations(), "Newton " + res[1] + " vs L-BFGS " + res[0]);

    }
}
