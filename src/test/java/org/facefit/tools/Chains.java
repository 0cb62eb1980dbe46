package org.facefit.tools;

/**
 * Vertex chains and polylines as the data builders walk them: boundary loops rotated and cut into arcs, index arrays
 * reversed and joined, 2D polylines reversed and sampled at an arc-length fraction.
 */
final class Chains {
    private Chains() {
    }

    /** {@code loop} rotated to start at {@code start}. */
    static int[] rotateTo(int[] loop, int start) {
        int k = 0;
        while (loop[k] != start) k++;
        int[] out = new int[loop.length];
        for (int i = 0; i < loop.length; i++) out[i] = loop[(k + i) % loop.length];
        return out;
    }

    /** The loop split at two of its vertices: [from ... to] following the loop's direction. */
    static int[] arc(int[] loop, int from, int to) {
        int[] r = rotateTo(loop, from);
        int k = 0;
        while (r[k] != to) k++;
        int[] out = new int[k + 1];
        System.arraycopy(r, 0, out, 0, k + 1);
        return out;
    }

    /** {@code a} in reverse order. */
    static int[] reverse(int[] a) {
        int[] r = new int[a.length];
        for (int i = 0; i < a.length; i++) r[i] = a[a.length - 1 - i];
        return r;
    }

    /** {@code first}, then {@code mid}, then {@code last}. */
    static int[] concat(int first, int[] mid, int last) {
        int[] out = new int[mid.length + 2];
        out[0] = first;
        System.arraycopy(mid, 0, out, 1, mid.length);
        out[out.length - 1] = last;
        return out;
    }

    /** The polyline {@code p} run backwards. */
    static double[][] reversePolyline(double[][] p) {
        double[][] r = new double[p.length][];
        for (int i = 0; i < p.length; i++) r[i] = p[p.length - 1 - i];
        return r;
    }

    /** The point at arc-length fraction f along a 2D polyline. */
    static double[] atFraction(double[][] p, double f) {
        double total = 0;
        for (int i = 1; i < p.length; i++) total += Math.hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]);
        double want = f * total, s = 0;
        for (int i = 1; i < p.length; i++) {
            double len = Math.hypot(p[i][0] - p[i - 1][0], p[i][1] - p[i - 1][1]);
            if (s + len >= want || i == p.length - 1) {
                double t = len > 0 ? Math.min(1, (want - s) / len) : 0;
                return new double[] {p[i - 1][0] + t * (p[i][0] - p[i - 1][0]), p[i - 1][1] + t * (p[i][1] - p[i - 1][1])};
            }
            s += len;
        }
        return p[p.length - 1];
    }

    /** x². */
    static double sq(double x) { return x * x; }
}
