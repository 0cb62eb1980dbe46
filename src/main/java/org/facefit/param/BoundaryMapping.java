package org.facefit.param;

import java.util.Arrays;

/**
 * Places a boundary loop of a 3D mesh on a convex 2D curve by chord length (the 3D length of the
 * boundary edges): the convex-boundary condition under which Floater's parameterization is an
 * embedding (Floater 2003, Tutte's theorem generalised).
 */
public final class BoundaryMapping {
    private BoundaryMapping() {}

    /** Total 3D length of the closed loop. */
    public static double loopLength(double[] positions, int[] loop) {
        double len = 0;
        for (int k = 0; k < loop.length; k++) len += dist(positions, loop[k], loop[(k + 1) % loop.length]);
        return len;
    }

    /** Cumulative chord length of each loop vertex divided by the loop length: t[0] = 0, increasing, below 1. */
    public static double[] chordParameters(double[] positions, int[] loop) {
        double total = loopLength(positions, loop);
        if (!(total > 0)) throw new IllegalArgumentException("boundary loop of zero length");
        double[] t = new double[loop.length];
        double acc = 0;
        for (int k = 1; k < loop.length; k++) {
            acc += dist(positions, loop[k - 1], loop[k]);
            t[k] = acc / total;
        }
        return t;
    }

    /**
     * The loop on the circle of centre (cx, cy) and radius r, counter-clockwise, by chord length:
     * #loop by 2 positions.
     */
    public static double[] toCircle(double[] positions, int[] loop, double cx, double cy, double r) {
        double[] t = chordParameters(positions, loop);
        double[] uv = new double[2 * loop.length];
        for (int k = 0; k < loop.length; k++) {
            double a = 2 * Math.PI * t[k];
            uv[2 * k] = cx + r * Math.cos(a);
            uv[2 * k + 1] = cy + r * Math.sin(a);
        }
        return uv;
    }

    /**
     * The loop on the closed convex polygon {@code corners} (#C by 2, in order), by chord length,
     * the first loop vertex on the first corner: #loop by 2 positions.
     */
    public static double[] toPolygon(double[] positions, int[] loop, double[] corners) {
        int c = corners.length / 2;
        if (c < 3) throw new IllegalArgumentException("a polygon needs 3 corners, got " + c);
        double[] cum = new double[c + 1];
        for (int k = 0; k < c; k++) {
            int m = (k + 1) % c;
            cum[k + 1] = cum[k] + Math.hypot(corners[2 * m] - corners[2 * k], corners[2 * m + 1] - corners[2 * k + 1]);
        }
        double[] t = chordParameters(positions, loop);
        double[] uv = new double[2 * loop.length];
        int seg = 0;
        for (int k = 0; k < loop.length; k++) {
            double s = t[k] * cum[c];
            while (seg < c - 1 && cum[seg + 1] < s) seg++;
            double f = cum[seg + 1] > cum[seg] ? (s - cum[seg]) / (cum[seg + 1] - cum[seg]) : 0;
            int m = (seg + 1) % c;
            uv[2 * k] = corners[2 * seg] + f * (corners[2 * m] - corners[2 * seg]);
            uv[2 * k + 1] = corners[2 * seg + 1] + f * (corners[2 * m + 1] - corners[2 * seg + 1]);
        }
        return uv;
    }

    /**
     * Convex hull of 2D points (#P by 2), counter-clockwise, without collinear points (Andrew's
     * monotone chain) — e.g. of the texture contour, as the convex polygon for {@link #toPolygon}.
     */
    public static double[] convexHull(double[] points) {
        int n = points.length / 2;
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) order[i] = i;
        Arrays.sort(order, (a, b) -> points[2 * a] != points[2 * b] ? Double.compare(points[2 * a], points[2 * b])
                : Double.compare(points[2 * a + 1], points[2 * b + 1]));
        int[] hull = new int[2 * n + 1];
        int k = 0;
        for (int pass = 0; pass < 2; pass++) {
            int start = k;
            for (int q = 0; q < n; q++) {
                int i = order[pass == 0 ? q : n - 1 - q];
                while (k >= start + 2 && cross(points, hull[k - 2], hull[k - 1], i) <= 0) k--;
                hull[k++] = i;
            }
            k--; // the last point starts the other chain
        }
        if (k < 3) throw new IllegalArgumentException("the points are collinear: no convex polygon");
        double[] out = new double[2 * k];
        for (int i = 0; i < k; i++) { out[2 * i] = points[2 * hull[i]]; out[2 * i + 1] = points[2 * hull[i] + 1]; }
        return out;
    }

    private static double cross(double[] p, int o, int a, int b) {
        return (p[2 * a] - p[2 * o]) * (p[2 * b + 1] - p[2 * o + 1]) - (p[2 * a + 1] - p[2 * o + 1]) * (p[2 * b] - p[2 * o]);
    }

    /** Signed area of a closed 2D polygon (#P by 2): positive when counter-clockwise. */
    public static double signedArea(double[] polygon) {
        int n = polygon.length / 2;
        double a = 0;
        for (int k = 0; k < n; k++) {
            int m = (k + 1) % n;
            a += polygon[2 * k] * polygon[2 * m + 1] - polygon[2 * m] * polygon[2 * k + 1];
        }
        return a / 2;
    }

    static double dist(double[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
