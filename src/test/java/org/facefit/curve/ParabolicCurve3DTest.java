package org.facefit.curve;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.joml.Vector3d;
import org.junit.jupiter.api.Test;

/** Eq. 2 of the FaceFit paper (§4.4) and the geometry derived from it. */
class ParabolicCurve3DTest {
    static final double TOL_EXACT = 1e-12;
    /** Finite differences with step 1e-5 are accurate to about step². */
    static final double TOL_FINITE_DIFF = 1e-8;
    /** Fine polyline (200k segments) versus the closed-form arc length. */
    static final double TOL_ARC = 1e-9;
    static final double TOL_CLOSEST = 1e-9;

    static final CurveFrame FRAME = CurveFrame.fromXAxis(new Vector3d(0.1, 6.6, 1.4), new Vector3d(1, 0.1, -0.2), new Vector3d(0.1, 0.2, 1));
    static final ParabolicCurve3D CURVE = new ParabolicCurve3D(FRAME, 0.25, 0.03, 0.13, -1, 1);

    @Test
    void cornersLieOnTheFrameXAxisAtPlusMinusL() {
        double[] a = CURVE.point(-0.25), b = CURVE.point(0.25), loc = new double[3];
        FRAME.toLocal(a[0], a[1], a[2], loc, 0);
        assertEquals(-0.25, loc[0], TOL_EXACT);
        assertEquals(0, loc[1], TOL_EXACT);
        assertEquals(0, loc[2], TOL_EXACT);
        FRAME.toLocal(b[0], b[1], b[2], loc, 0);
        assertEquals(0.25, loc[0], TOL_EXACT);
        double[] top = CURVE.point(0);
        FRAME.toLocal(top[0], top[1], top[2], loc, 0);
        assertEquals(0.03, loc[1], TOL_EXACT, "w is the XY height at t = 0");
        assertEquals(0.13, loc[2], TOL_EXACT, "h is the XZ height at t = 0");
    }

    @Test
    void derivativesMatchFiniteDifferences() {
        double e = 1e-5;
        for (double t : new double[] {-0.2, -0.05, 0, 0.11, 0.24}) {
            double[] d = new double[3], dd = new double[3];
            CURVE.derivative(t, d, 0);
            CURVE.secondDerivative(t, dd, 0);
            double[] p = CURVE.point(t + e), m = CURVE.point(t - e), c = CURVE.point(t);
            for (int k = 0; k < 3; k++) {
                assertEquals((p[k] - m[k]) / (2 * e), d[k], TOL_FINITE_DIFF);
                assertEquals((p[k] - 2 * c[k] + m[k]) / (e * e), dd[k], 1e-4);
            }
        }
    }

    @Test
    void closedFormArcLengthMatchesAFinePolyline() {
        ParabolicCurve3D c = CURVE.withRange(-0.8, 0.6);
        int n = 200_000;
        double s = 0;
        double[] prev = c.point(c.t0());
        for (int i = 1; i <= n; i++) {
            double[] q = c.point(c.t0() + (c.t1() - c.t0()) * i / n);
            s += Math.sqrt(Math.pow(q[0] - prev[0], 2) + Math.pow(q[1] - prev[1], 2) + Math.pow(q[2] - prev[2], 2));
            prev = q;
        }
        assertEquals(s, c.arcLength(), TOL_ARC);
        assertEquals(0.5, CURVE.withW(0).withH(0).arcLength(), TOL_EXACT, "a flat curve is the segment 2L");
    }

    @Test
    void arcLengthSamplesAreEquallySpaced() {
        int n = 17;
        double[] t = CURVE.arcLengthParameters(n);
        double step = CURVE.arcLength() / (n - 1);
        for (int i = 1; i < n; i++) assertEquals(step, CURVE.arcLength(t[i - 1], t[i]), 1e-10);
        double[] pts = CURVE.sampleByArcLength(n);
        assertEquals(3 * n, pts.length);
        double[] end = CURVE.point(0.25);
        assertEquals(end[0], pts[3 * n - 3], TOL_EXACT);
    }

    @Test
    void closestPointIsTheGlobalMinimumOverTheRange() {
        Random rnd = new Random(7);
        ParabolicCurve3D c = new ParabolicCurve3D(FRAME, 0.25, 0.2, 0.3, -0.9, 0.7); // strongly bent
        for (int trial = 0; trial < 200; trial++) {
            double[] q = {0.1 + rnd.nextGaussian() * 0.3, 6.6 + rnd.nextGaussian() * 0.3, 1.4 + rnd.nextGaussian() * 0.3};
            double t = c.closestParameter(q[0], q[1], q[2]);
            assertTrue(t >= c.t0() && t <= c.t1());
            double best = Double.POSITIVE_INFINITY;
            for (int i = 0; i <= 20000; i++) {
                double[] p = c.point(c.t0() + (c.t1() - c.t0()) * i / 20000.0);
                best = Math.min(best, Math.sqrt(Math.pow(p[0] - q[0], 2) + Math.pow(p[1] - q[1], 2) + Math.pow(p[2] - q[2], 2)));
            }
            assertTrue(c.distance(q[0], q[1], q[2]) <= best + TOL_CLOSEST, "closest point no worse than a dense scan");
        }
        double[] on = c.point(0.05);
        assertEquals(0.05, c.closestParameter(on[0], on[1], on[2]), TOL_CLOSEST);
    }

    @Test
    void boundsContainDenseSamplesAndAreTight() {
        double[] box = CURVE.bounds();
        double[] seen = {1e9, 1e9, 1e9, -1e9, -1e9, -1e9};
        for (int i = 0; i <= 10000; i++) {
            double[] p = CURVE.point(-0.25 + 0.5 * i / 10000.0);
            for (int k = 0; k < 3; k++) {
                assertTrue(p[k] >= box[k] - TOL_EXACT && p[k] <= box[k + 3] + TOL_EXACT);
                seen[k] = Math.min(seen[k], p[k]);
                seen[k + 3] = Math.max(seen[k + 3], p[k]);
            }
        }
        for (int k = 0; k < 6; k++) assertEquals(seen[k], box[k], 1e-8);
    }

    @Test
    void badArgumentsAreRejected() {
        assertThrows(IllegalArgumentException.class, () -> new ParabolicCurve3D(FRAME, 0, 0, 0, -1, 1));
        assertThrows(IllegalArgumentException.class, () -> new ParabolicCurve3D(FRAME, 1, 0, 0, 0.5, 0.2));
        assertThrows(IllegalArgumentException.class, () -> CURVE.arcLengthParameters(1));
        assertThrows(IllegalArgumentException.class, () -> CurveFrame.fromXAxis(new Vector3d(), new Vector3d(0, 0, 1), new Vector3d(0, 0, 2)));
    }

    @Test
    void frameRoundTripsAndQuaternionAgrees() {
        double[] w = new double[3], l = new double[3];
        FRAME.toWorld(0.3, -0.2, 0.5, w, 0);
        FRAME.toLocal(w[0], w[1], w[2], l, 0);
        assertEquals(0.3, l[0], TOL_EXACT);
        assertEquals(-0.2, l[1], TOL_EXACT);
        assertEquals(0.5, l[2], TOL_EXACT);
        CurveFrame again = CurveFrame.of(FRAME.centre(new Vector3d()), FRAME.orientation(new org.joml.Quaterniond()));
        assertTrue(again.maxDifference(FRAME) < 1e-12);
    }
}
