package org.facefit.texture;

import java.util.ArrayDeque;
import java.util.Arrays;

/**
 * Exact minimum of a binary labelling energy over a small graph (the superpixels of a portrait): unary costs
 * per node plus a Potts cost w<sub>ij</sub> per pair of neighbours with different labels, minimised by a minimum
 * s–t cut (Greig, Porteous, Seheult 1989; Boykov, Jolly 2001 for the segmentation form). The maximum flow is
 * Edmonds–Karp (shortest augmenting paths by breadth-first search) on a dense capacity matrix: a few hundred
 * nodes, so O(n²) memory is small and the cost is dominated by the few hundred augmentations.
 *
 * <p>Calling order: {@link #SuperpixelCut(int)}, then {@link #unary} and {@link #pair} in any order, then
 * {@link #solve}. Costs must be ≥ 0 (infinite allowed for a fixed label).
 */
final class SuperpixelCut {
    private final int n, s, t;
    private final double[][] cap;

    /** A graph of {@code nodes} nodes, all costs 0. */
    SuperpixelCut(int nodes) {
        n = nodes + 2;
        s = nodes;
        t = nodes + 1;
        cap = new double[n][n];
    }

    /** Node {@code i} costs {@code costA} when labelled A (false) and {@code costB} when labelled B (true). */
    void unary(int i, double costA, double costB) {
        if (!(costA >= 0 && costB >= 0)) throw new IllegalArgumentException("unary costs must be >= 0: " + costA + ", " + costB);
        // cut s→i labels i B (i on the sink side), cut i→t labels it A
        cap[s][i] += costB;
        cap[i][t] += costA;
    }

    /** Neighbours {@code i} and {@code j} cost {@code w} when their labels differ. */
    void pair(int i, int j, double w) {
        if (!(w >= 0)) throw new IllegalArgumentException("pair cost must be >= 0: " + w);
        if (i == j) return;
        cap[i][j] += w;
        cap[j][i] += w;
    }

    /** The minimum-energy labelling: true = label B (the nodes on the sink side of the minimum cut). */
    boolean[] solve() {
        double[][] r = new double[n][];
        for (int i = 0; i < n; i++) r[i] = cap[i].clone();
        int[] parent = new int[n];
        ArrayDeque<Integer> q = new ArrayDeque<>();
        while (true) {
            Arrays.fill(parent, -1);
            parent[s] = s;
            q.clear();
            q.add(s);
            while (!q.isEmpty() && parent[t] < 0) {
                int u = q.poll();
                for (int v = 0; v < n; v++) {
                    if (parent[v] < 0 && r[u][v] > 1e-12) {
                        parent[v] = u;
                        q.add(v);
                    }
                }
            }
            if (parent[t] < 0) break;
            double f = Double.POSITIVE_INFINITY;
            for (int v = t; v != s; v = parent[v]) f = Math.min(f, r[parent[v]][v]);
            if (Double.isInfinite(f)) throw new IllegalStateException("an infinite path from source to sink");
            for (int v = t; v != s; v = parent[v]) {
                r[parent[v]][v] -= f;
                r[v][parent[v]] += f;
            }
        }
        boolean[] b = new boolean[n - 2];
        for (int i = 0; i < n - 2; i++) b[i] = parent[i] < 0;
        return b;
    }
}
