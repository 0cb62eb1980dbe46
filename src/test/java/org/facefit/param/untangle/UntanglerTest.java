package org.facefit.param.untangle;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class UntanglerTest {
    /** Finite-difference step and relative tolerance for the energy's gradient. */
    static final double FD_STEP = 1e-6, TOL_GRADIENT_REL = 1e-5;
    /** L-BFGS on Rosenbrock's function: distance of the minimiser from (1, 1). */
    static final double TOL_ROSENBROCK = 1e-5;

    /** An n×n vertex grid of the unit square (z = 0), two triangles per cell, counter-clockwise. */
    static double[] gridPositions(int n) {
        double[] p = new double[3 * n * n];
        for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) {
            int v = j * n + i;
            p[3 * v] = i / (n - 1.0);
            p[3 * v + 1] = j / (n - 1.0);
        }
        return p;
    }

    static int[] gridTriangles(int n) {
        int[] t = new int[6 * (n - 1) * (n - 1)];
        int w = 0;
        for (int j = 0; j < n - 1; j++) for (int i = 0; i < n - 1; i++) {
            int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            t[w++] = a; t[w++] = b; t[w++] = d;
            t[w++] = a; t[w++] = d; t[w++] = c;
        }
        return t;
    }

    static double[] uvOf(double[] p) {
        double[] uv = new double[2 * p.length / 3];
        for (int v = 0; v < uv.length / 2; v++) { uv[2 * v] = p[3 * v]; uv[2 * v + 1] = p[3 * v + 1]; }
        return uv;
    }

    static boolean[] borderPinned(int n) {
        boolean[] pin = new boolean[n * n];
        for (int j = 0; j < n; j++) for (int i = 0; i < n; i++) pin[j * n + i] = i == 0 || j == 0 || i == n - 1 || j == n - 1;
        return pin;
    }

    @Test
    void foldedGridEndsFoldFreeWithPinnedVerticesUnchanged() {
        int n = 9;
        double[] p = gridPositions(n);
        int[] t = gridTriangles(n);
        double[] uv = uvOf(p);
        // throw one interior vertex across two rings of its neighbours, and pin a few inner vertices too
        int moved = 3 * n + 3;
        uv[2 * moved] += 0.33;
        uv[2 * moved + 1] += 0.21;
        boolean[] pin = borderPinned(n);
        pin[5 * n + 6] = true;
        pin[2 * n + 6] = true;
        Untangler u = Untangler.precompute(p, t, pin);
        int before = count(u.bad(uv, 1));
        assertTrue(before >= 2, "the test map must fold: " + before);
        double[] start = uv.clone();
        Untangler.Result r = u.solve(uv);
        assertTrue(r.foldFree(), r.toString());
        assertEquals(0, count(u.bad(uv, 1)));
        assertEquals(before, r.badBefore());
        for (int v = 0; v < n * n; v++) {
            if (!pin[v]) continue;
            assertEquals(start[2 * v], uv[2 * v], 0.0, "pinned vertex " + v);
            assertEquals(start[2 * v + 1], uv[2 * v + 1], 0.0, "pinned vertex " + v);
        }
    }

    @Test
    void aStopConditionEndsTheSolveBetweenStepsAndALaterSolveFinishes() {
        int n = 9;
        double[] p = gridPositions(n);
        double[] uv = uvOf(p);
        int moved = 3 * n + 3;
        uv[2 * moved] += 0.33;
        uv[2 * moved + 1] += 0.21;
        int[] asked = new int[1];
        Untangler u = Untangler.precompute(p, gridTriangles(n), borderPinned(n)).stopWhen(() -> ++asked[0] < 0);
        assertTrue(u.solve(uv.clone()).foldFree());
        int checks = asked[0];
        assertTrue(checks >= 2, "a solve asks before every round and ε step: " + checks);
        asked[0] = 0;
        int stopAt = checks / 2 + 1;
        u.stopWhen(() -> ++asked[0] >= stopAt);
        double[] first = uv.clone();
        assertThrows(Untangler.Stopped.class, () -> u.solve(first));
        assertEquals(stopAt, asked[0], "it stopped at the first question answered yes");
        u.stopWhen(null);
        assertTrue(u.solve(uv).foldFree(), "without the stop the same untangler finishes");
    }

    /** Smallest gain of the smallest UV triangle area that {@link Untangler#relax} must bring to a sliver. */
    static final double MIN_SLIVER_GAIN = 10;

    @Test
    void relaxOpensASliverNearTheRegionAndLeavesTheRestExactly() {
        int n = 15;
        double[] p = gridPositions(n);
        int[] t = gridTriangles(n);
        double[] uv = uvOf(p);
        // push vertex (7, 7) almost onto its neighbour's diagonal: fold-free, but slivers
        int v = 7 * n + 7, far = 2 * n + 2;
        double h = 1 / (n - 1.0);
        uv[2 * v] += 0.98 * h;
        uv[2 * v + 1] += 0.98 * h;
        Untangler u = Untangler.precompute(p, t, borderPinned(n));
        assertEquals(0, count(u.bad(uv, 1)), "the start is fold-free");
        double before = minArea(uv, t);
        double[] start = uv.clone();
        boolean[] region = new boolean[n * n];
        region[v] = true;
        Untangler.Result r = u.relax(uv, region, 2);
        assertTrue(r.foldFree(), "relaxed: " + r);
        assertEquals(0, count(u.bad(uv, 1)), "no bad triangle after relax");
        assertTrue(minArea(uv, t) >= MIN_SLIVER_GAIN * before, "smallest area " + before + " -> " + minArea(uv, t));
        assertTrue(uv[2 * v] != start[2 * v], "the region's vertex moved");
        assertEquals(start[2 * far], uv[2 * far], 0.0, "a vertex 5 rings away is constant");
        assertEquals(start[2 * far + 1], uv[2 * far + 1], 0.0, "a vertex 5 rings away is constant");
    }

    static double minArea(double[] uv, int[] t) {
        double m = Double.POSITIVE_INFINITY;
        for (int f = 0; f < t.length / 3; f++) {
            int i = t[3 * f], j = t[3 * f + 1], k = t[3 * f + 2];
            double ux = uv[2 * j] - uv[2 * i], uy = uv[2 * j + 1] - uv[2 * i + 1];
            double vx = uv[2 * k] - uv[2 * i], vy = uv[2 * k + 1] - uv[2 * i + 1];
            m = Math.min(m, (ux * vy - vx * uy) / 2);
        }
        return m;
    }

    @Test
    void foldFreeMapIsLeftExactlyWhereItIs() {
        int n = 7;
        double[] p = gridPositions(n);
        double[] uv = uvOf(p);
        for (int v = 0; v < n * n; v++) { // a smooth, injective, non-affine map
            double x = uv[2 * v], y = uv[2 * v + 1];
            uv[2 * v] = x + 0.1 * x * y;
            uv[2 * v + 1] = y + 0.05 * x * x;
        }
        double[] start = uv.clone();
        Untangler.Result r = Untangler.precompute(p, gridTriangles(n), borderPinned(n)).solve(uv);
        assertEquals(0, r.badBefore());
        assertEquals(0, r.rounds());
        for (int i = 0; i < uv.length; i++) assertEquals(start[i], uv[i], 0.0, "uv " + i);
    }

    @Test
    void onlyVerticesNearTheFoldMove() {
        int n = 21;
        double[] p = gridPositions(n);
        double[] uv = uvOf(p);
        int moved = 3 * n + 3;
        uv[2 * moved] += 0.12;
        uv[2 * moved + 1] += 0.1;
        double[] start = uv.clone();
        Untangler.Result r = Untangler.precompute(p, gridTriangles(n), borderPinned(n)).solve(uv);
        assertTrue(r.foldFree(), r.toString());
        // the far corner is more than the zone's rings away from the fold
        int far = (n - 3) * n + (n - 3);
        assertEquals(start[2 * far], uv[2 * far], 0.0);
        assertEquals(start[2 * far + 1], uv[2 * far + 1], 0.0);
        assertTrue(r.freeVertices() < (n - 2) * (n - 2), r.toString());
    }

    @Test
    void mirroredMapIsUntangledInItsOwnOrientation() {
        int n = 9;
        double[] p = gridPositions(n);
        double[] uv = uvOf(p);
        for (int v = 0; v < n * n; v++) uv[2 * v] = 1 - uv[2 * v]; // clockwise majority
        int moved = 4 * n + 4;
        uv[2 * moved] -= 0.3;
        Untangler u = Untangler.precompute(p, gridTriangles(n), borderPinned(n));
        assertEquals(-1, u.orientation(uv));
        Untangler.Result r = u.solve(uv);
        assertTrue(r.badBefore() > 0 && r.foldFree(), r.toString());
        assertEquals(0, count(u.bad(uv, -1)));
    }

    @Test
    void flippedTriangleWithAllVerticesPinnedIsReported() {
        int n = 5;
        double[] p = gridPositions(n);
        int[] t = gridTriangles(n);
        double[] uv = uvOf(p);
        boolean[] pin = new boolean[n * n];
        java.util.Arrays.fill(pin, true);
        uv[2 * (2 * n + 2)] += 0.4; // an interior vertex, pinned: nothing can move
        Untangler.Result r = Untangler.precompute(p, t, pin).solve(uv);
        assertTrue(r.badAfter() > 0);
        assertEquals(r.badAfter(), r.pinnedBad());
    }

    /**
     * An impossible fold (the free vertex's pinned one-ring crosses itself): once a round on a zone
     * that can no longer grow removed nothing, the untangler stops instead of repeating that round
     * up to {@code maxRounds} times.
     */
    @Test
    void stalledZoneStopsAfterARoundWithoutProgress() {
        int n = 7;
        double[] p = gridPositions(n);
        int[] t = gridTriangles(n);
        double[] uv = uvOf(p);
        boolean[] pin = new boolean[n * n];
        java.util.Arrays.fill(pin, true);
        int c = 3 * n + 3;
        pin[c] = false;
        double h = 1.0 / (n - 1);
        uv[2 * (c - 1)] += 2.5 * h; // left neighbour pushed right of the centre
        uv[2 * (c + 1)] -= 2.5 * h; // right neighbour pushed left of it
        Untangler u = Untangler.precompute(p, t, pin);
        Untangler.Config cfg = Untangler.LBFGS;
        Untangler.Result r = u.solve(uv, cfg);
        assertTrue(r.badAfter() > 0, r.toString());
        assertTrue(r.rounds() <= 2 && r.rounds() < cfg.maxRounds(), "rounds " + r.rounds() + " of at most " + cfg.maxRounds());
    }

    @Test
    void energyGradientMatchesFiniteDifferences() {
        int n = 4;
        double[] p = gridPositions(n);
        for (int v = 0; v < n * n; v++) p[3 * v + 2] = 0.3 * p[3 * v] * p[3 * v + 1]; // not planar
        int[] t = gridTriangles(n);
        double[] uv = uvOf(p);
        int[] var = new int[n * n];
        java.util.Arrays.fill(var, -1);
        var[n + 1] = 0;
        var[2 * n + 2] = 1;
        double[] x = {uv[2 * (n + 1)] + 0.5, uv[2 * (n + 1) + 1] + 0.2, uv[2 * (2 * n + 2)] - 0.1, uv[2 * (2 * n + 2) + 1]};
        FoldoverFreeEnergy e = new FoldoverFreeEnergy(p, t, var, uv, 1);
        assertTrue(e.minDet(x) < 0, "the point must be folded");
        e.epsilon(0.05);
        double[] g = new double[4];
        e.evaluate(x, g);
        for (int i = 0; i < 4; i++) {
            double[] a = x.clone(), b = x.clone();
            a[i] += FD_STEP;
            b[i] -= FD_STEP;
            double fd = (e.value(a) - e.value(b)) / (2 * FD_STEP);
            assertEquals(fd, g[i], TOL_GRADIENT_REL * Math.max(1, Math.abs(fd)), "d/dx" + i);
        }
    }

    @Test
    void lbfgsFindsRosenbrocksMinimum() {
        Lbfgs.Objective rosen = (x, g) -> {
            double a = 1 - x[0], b = x[1] - x[0] * x[0];
            g[0] = -2 * a - 400 * x[0] * b;
            g[1] = 200 * b;
            return a * a + 100 * b * b;
        };
        double[] x = {-1.2, 1};
        Lbfgs.Result r = new Lbfgs(2, 6).minimize(rosen, x, 500, 1e-10, 0);
        assertTrue(r.converged(), r.toString());
        assertEquals(1, x[0], TOL_ROSENBROCK);
        assertEquals(1, x[1], TOL_ROSENBROCK);
    }

    static int count(boolean[] b) {
        int n = 0;
        for (boolean x : b) if (x) n++;
        return n;
    }

    @Test
    void configWithMethodsChangeOneSettingEach() {
        Untangler.Config d = Untangler.DEFAULT;
        // the presets differ from DEFAULT exactly in the settings their Javadoc names
        assertEquals(d.withMethod(Untangler.Method.NEWTON), Untangler.NEWTON);
        assertEquals(d.withInitialRings(6).withMaxInner(30).withInnerRelTol(1e-9).withSettled(1e-5), Untangler.LBFGS);
        // each with… keeps everything else: setting the value it already has gives an equal config
        Untangler.Config[] same = {d.withInitialRings(d.initialRings()), d.withRingGrowth(d.ringGrowth()), d.withMaxRounds(d.maxRounds()),
            d.withMaxOuter(d.maxOuter()), d.withMaxInner(d.maxInner()), d.withInnerRelTol(d.innerRelTol()), d.withSettled(d.settled()),
            d.withPreconditionAbove(d.preconditionAbove()), d.withMethod(d.method()), d.withNewtonMaxFree(d.newtonMaxFree()),
            d.withNewtonSigmaFloor(d.newtonSigmaFloor()), d.withPolishSteps(d.polishSteps()), d.withFallbackInner(d.fallbackInner())};
        for (Untangler.Config c : same) assertEquals(d, c);
        assertEquals(7, d.withPolishSteps(7).polishSteps());
        assertNotEquals(d, d.withNewtonSigmaFloor(0.5));
        assertThrows(IllegalArgumentException.class, () -> d.withNewtonSigmaFloor(1));
        assertThrows(IllegalArgumentException.class, () -> d.withFallbackInner(0));
        assertThrows(IllegalArgumentException.class, () -> d.withInitialRings(0));
    }

    @Test
    void newtonAndItsLbfgsFallbackBothUntangleTheGrid() {
        // newtonMaxFree 0 sends every part to the L-BFGS fallback (fallbackInner iterations per ε)
        int n = 9;
        double[] p = gridPositions(n);
        int[] t = gridTriangles(n);
        Untangler u = Untangler.precompute(p, t, borderPinned(n));
        for (Untangler.Config c : new Untangler.Config[] {Untangler.NEWTON, Untangler.NEWTON.withNewtonMaxFree(0)}) {
            double[] uv = uvOf(p);
            uv[2 * (3 * n + 3)] += 0.33;
            uv[2 * (3 * n + 3) + 1] += 0.21;
            Untangler.Result r = u.solve(uv, c);
            assertTrue(r.badBefore() > 0, "the moved vertex folds triangles");
            assertTrue(r.foldFree(), c + ": " + r);
        }
    }
}
