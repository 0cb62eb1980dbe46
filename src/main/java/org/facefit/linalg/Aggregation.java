package org.facefit.linalg;

import java.util.Arrays;

/**
 * The aggregates of smoothed-aggregation multigrid (Vaněk, Mandel and Brezina, "Algebraic multigrid
 * by smoothed aggregation for second and fourth order elliptic problems", Computing 56, 1996, §3):
 * disjoint groups of unknowns, each a root and its strongly coupled neighbours, that become the
 * unknowns of the next coarser level. j is a strong neighbour of i when
 * {@code |a_ij| ≥ θ √|a_ii a_jj|} or {@code |a_ji| ≥ θ √|a_ii a_jj|} (the test made symmetric, so
 * that a non-symmetric matrix gives an undirected graph).
 */
final class Aggregation {
    /** Aggregate of each unknown, 0 .. count − 1. */
    final int[] of;
    final int count;

    private Aggregation(int[] of, int count) {
        this.of = of;
        this.count = count;
    }

    /**
     * Three greedy passes: a root whose strong neighbours are all free takes them; each remaining
     * unknown joins the first aggregate among its strong neighbours; what is still free forms new
     * aggregates with its free neighbours (an unknown without strong neighbours is alone).
     */
    static Aggregation of(CsrMatrix a, CsrMatrix at, double[] diag, double theta) {
        int n = a.rows;
        int[][] graph = strongGraph(a, at, diag, theta);
        int[] gs = graph[0], gc = graph[1];
        int[] agg = new int[n];
        Arrays.fill(agg, -1);
        int count = 0;
        for (int i = 0; i < n; i++) {
            if (agg[i] >= 0) continue;
            boolean free = true;
            for (int q = gs[i]; q < gs[i + 1] && free; q++) free = agg[gc[q]] < 0;
            if (!free || gs[i] == gs[i + 1]) continue;
            agg[i] = count;
            for (int q = gs[i]; q < gs[i + 1]; q++) agg[gc[q]] = count;
            count++;
        }
        int[] first = agg.clone();
        for (int i = 0; i < n; i++) {
            if (agg[i] >= 0) continue;
            for (int q = gs[i]; q < gs[i + 1]; q++) {
                if (first[gc[q]] >= 0) { agg[i] = first[gc[q]]; break; }
            }
        }
        for (int i = 0; i < n; i++) {
            if (agg[i] >= 0) continue;
            agg[i] = count;
            for (int q = gs[i]; q < gs[i + 1]; q++) if (agg[gc[q]] < 0) agg[gc[q]] = count;
            count++;
        }
        return new Aggregation(agg, count);
    }

    /** The strong neighbours of every unknown (no self loops), as {start, neighbours}. */
    private static int[][] strongGraph(CsrMatrix a, CsrMatrix at, double[] diag, double theta) {
        int n = a.rows;
        int[] gs = new int[n + 1];
        int[] gc = new int[a.nonZeros() + at.nonZeros()];
        int[] mark = new int[n];
        Arrays.fill(mark, -1);
        int nz = 0;
        for (int i = 0; i < n; i++) {
            mark[i] = i;
            for (int pass = 0; pass < 2; pass++) {
                CsrMatrix m = pass == 0 ? a : at;
                for (int q = m.start[i]; q < m.start[i + 1]; q++) {
                    int j = m.col[q];
                    if (mark[j] == i) continue;
                    if (Math.abs(m.val[q]) >= theta * Math.sqrt(Math.abs(diag[i] * diag[j]))) {
                        mark[j] = i;
                        gc[nz++] = j;
                    }
                }
            }
            gs[i + 1] = nz;
        }
        return new int[][] {gs, gc};
    }
}
