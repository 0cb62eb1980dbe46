package org.facefit.param;

import java.util.Arrays;

/**
 * The unnormalised mean value sums of a point against a chosen part of the polygon slots of a
 * {@link BarycentricMapper} (Hormann and Floater 2006, Eq. 7, signed angles): for each chosen slot j
 * the weight {@code w_j = (tan(α_{j−1}/2) + tan(α_j/2)) / r_j} split between its two controls by the
 * contour interpolation. The sums of all slots divided by their total are a row of M; the drag
 * step ({@link DragRows}) adds a part that moves (computed here every step) to a part that does not
 * (interpolated from a grid).
 *
 * <p>Layout (structure of arrays, branch-free loops): the chosen slots of each loop form maximal
 * cyclic segments of consecutive slots; a segment occupies the positions [s − 1, e] of the extended
 * arrays — a copy of the slot before it, its slots, a copy of the slot after it — so every edge j→j+1
 * and every previous j−1 of a real position is a plain neighbour (a whole loop: its last and first
 * slots as the copies). Pad positions are never summed; positions between segments pair unrelated
 * slots and are never read. Slots with the same control pair in a row of a segment form a run: one
 * pair of sums per run.
 */
final class MeanValueKernel {
    final int count;            // extended positions
    final int[] slot;           // polygon slot of each extended position (pads included)
    final boolean[] real;       // whether a position is summed (not a pad)
    final double[] ex, ey;      // flat positions, extended
    private final double[] ea, eb; // interpolation weights 1 − w_B and w_B
    private int runCount;
    private int[] runStart, runEnd, runA, runB;
    private final int slotCount;

    /** Per-thread work arrays of {@link #accumulate} ({@code n} ≥ the largest kernel's {@link #count}). */
    static final class Scratch {
        final double[] r, t, w;
        Scratch(int n) { r = new double[n]; t = new double[n]; w = new double[n]; }
    }

    /**
     * The kernel of the slots with {@code chosen[slot]} (null: all), loops given as slot ranges
     * {@code [loopStart[l], loopStart[l + 1])} in polygon order.
     */
    MeanValueKernel(int[] loopStart, boolean[] chosen) {
        int loops = loopStart.length - 1;
        slotCount = loopStart[loops];
        int[] sl = new int[3 * slotCount + 2 * loops];
        boolean[] re = new boolean[sl.length];
        int n = 0;
        for (int l = 0; l < loops; l++) {
            int b = loopStart[l], len = loopStart[l + 1] - b;
            int k0 = -1; // a slot not chosen, where the cyclic sweep starts
            for (int k = 0; k < len; k++) if (chosen != null && !chosen[b + k]) { k0 = k; break; }
            if (k0 < 0) { // the whole loop, wrap-around copies
                sl[n++] = b + len - 1;
                for (int k = 0; k < len; k++) { re[n] = true; sl[n++] = b + k; }
                sl[n++] = b;
                continue;
            }
            for (int i = 1; i <= len; i++) {
                int k = (k0 + i) % len;
                if (!chosen[b + k]) continue;
                int prev = (k - 1 + len) % len;
                if (chosen[b + prev]) continue; // inside a segment already written
                // a segment starts at k: pad, chosen slots, pad
                sl[n++] = b + prev;
                int j = k, steps = 0;
                while (chosen[b + j] && steps < len) { re[n] = true; sl[n++] = b + j; j = (j + 1) % len; steps++; }
                sl[n++] = b + j;
            }
        }
        count = n;
        slot = Arrays.copyOf(sl, n);
        real = Arrays.copyOf(re, n);
        ex = new double[n]; ey = new double[n]; ea = new double[n]; eb = new double[n];
    }

    /** Reads the flat positions of every position's slot ({@code slotVertex}: the mesh vertex of each slot). */
    void readPositions(int[] slotVertex, double[] flatUV) {
        for (int i = 0; i < count; i++) {
            int v = slotVertex[slot[i]];
            ex[i] = flatUV[2 * v];
            ey[i] = flatUV[2 * v + 1];
        }
    }

    /** Sets the interpolation (per slot: controls A, B and weight of B) and the runs of equal control pairs. */
    void setInterpolation(int[] slotA, int[] slotB, double[] slotWB) {
        int[] rs = new int[count], rend = new int[count], ra = new int[count], rb = new int[count];
        int nr = 0;
        boolean open = false;
        for (int i = 0; i < count; i++) {
            if (!real[i]) { open = false; continue; }
            int p = slot[i];
            ea[i] = 1 - slotWB[p];
            eb[i] = slotWB[p];
            if (!open || slotA[p] != ra[nr - 1] || slotB[p] != rb[nr - 1]) {
                rs[nr] = i; ra[nr] = slotA[p]; rb[nr] = slotB[p]; nr++;
                open = true;
            }
            rend[nr - 1] = i + 1;
        }
        runCount = nr;
        runStart = Arrays.copyOf(rs, nr); runEnd = Arrays.copyOf(rend, nr);
        runA = Arrays.copyOf(ra, nr); runB = Arrays.copyOf(rb, nr);
    }

    /**
     * Adds the unnormalised sums of the point (x, y) to {@code out[off + control]} and returns their
     * total (the part's share of Σ w). Three branch-free loops over the extended positions
     * (distances; tan(α_j/2) = (a_j × a_{j+1}) / D_j, D_j = r_j r_{j+1} + a_j · a_{j+1}, a_j = p_j − x,
     * with one division giving both 1/D_j and 1/r_j; the weights), then one pair of sums per run.
     */
    double accumulate(double x, double y, double[] out, int off, Scratch s) {
        int n = count;
        if (n == 0) return 0;
        double[] ex = this.ex, ey = this.ey, rr = s.r, t = s.t, w = s.w;
        for (int j = 0; j < n; j++) {
            double ax = ex[j] - x, ay = ey[j] - y;
            rr[j] = Math.sqrt(ax * ax + ay * ay);
        }
        for (int j = 0; j + 1 < n; j++) {
            double ax = ex[j] - x, ay = ey[j] - y, bx = ex[j + 1] - x, by = ey[j + 1] - y;
            double rj = rr[j], d = rj * rr[j + 1] + ax * bx + ay * by;
            double q = 1 / (rj * d);
            t[j] = (ax * by - ay * bx) * rj * q;
            w[j] = d * q;
        }
        for (int j = 1; j + 1 < n; j++) w[j] = (t[j - 1] + t[j]) * w[j];
        double sum = 0;
        for (int q = 0; q < runCount; q++) {
            double sa = 0, sb = 0;
            for (int j = runStart[q], e = runEnd[q]; j < e; j++) {
                sa += w[j] * ea[j];
                sb += w[j] * eb[j];
            }
            out[off + runA[q]] += sa;
            out[off + runB[q]] += sb;
            sum += sa + sb;
        }
        return sum;
    }

    /**
     * Smallest distance from (x, y) to a position of this kernel (pads included), after {@link #accumulate} of that point with {@code s}.
     */
    double nearest(Scratch s) {
        double m = Double.POSITIVE_INFINITY;
        for (int j = 0; j < count; j++) m = Math.min(m, s.r[j]);
        return m;
    }

    /** Longest edge between consecutive positions of a segment (pad edges included). */
    double longestEdge() {
        double m = 0;
        for (int j = 0; j + 1 < count; j++) {
            if (!real[j] && !real[j + 1]) continue; // between two segments
            double dx = ex[j + 1] - ex[j], dy = ey[j + 1] - ey[j];
            m = Math.max(m, Math.sqrt(dx * dx + dy * dy));
        }
        return m;
    }

    int slotCount() { return slotCount; }
}
