package org.facefit.texture;

import java.util.ArrayDeque;
import java.util.Arrays;

/**
 * Exact minimum of a binary labelling energy over a small graph (the superpixels of a portrait): unary costs
 * per node plus a Potts cost w<sub>ij</sub> per pair of neighbours with different labels, minimised by a minimum
 * s–t cut (Greig, Porteous, Seheult 1989; Boykov, Jolly 2001 for the segmentation form). The maximum flow is
 * Edmonds–Karp (shortest augmenting paths by breadth-first search) on the residual graph's arcs in
 * compressed rows: a superpixel graph has a few neighbours per node, so a search costs O(nodes), not O(nodes²).
 *
 * <p>Calling order: {@link #SuperpixelCut(int)}, then {@link #unary} and {@link #pair} in any order, then
 * {@link #solve}. Costs must be ≥ 0 (infinite allowed for a fixed label).
 */
final class SuperpixelCut {
    private final int n, s, t;
    private final java.util.List<java.util.Map<Integer, double[]>> edges = new java.util.ArrayList<>();

    /** A graph of {@code nodes} nodes, all costs 0. */
    SuperpixelCut(int nodes) {
        n = nodes + 2;
        s = nodes;
        t = nodes + 1;
        for (int i = 0; i < n; i++) edges.add(new java.util.HashMap<>());
    }

    /** Node {@code i} costs {@code costA} when labelled A (false) and {@code costB} when labelled B (true). */
    void unary(int i, double costA, double costB) {
        if (!(costA >= 0 && costB >= 0)) throw new IllegalArgumentException("unary costs must be >= 0: " + costA + ", " + costB);
        // cut s→i labels i B (i on the sink side), cut i→t labels it A
        add(s, i, costB);
        add(i, t, costA);
    }

    /** Neighbours {@code i} and {@code j} cost {@code w} when their labels differ. */
    void pair(int i, int j, double w) {
        if (!(w >= 0)) throw new IllegalArgumentException("pair cost must be >= 0: " + w);
        if (i == j) return;
        add(i, j, w);
        add(j, i, w);
    }

    /** Adds capacity c to u→v (and the reverse arc with 0, for the residual graph). */
    private void add(int u, int v, double c) {
        edges.get(u).computeIfAbsent(v, k -> new double[1])[0] += c;
        edges.get(v).computeIfAbsent(u, k -> new double[1]);
    }

    /** The minimum-energy labelling: true = label B (the nodes on the sink side of the minimum cut). */
    boolean[] solve() {
        // residual graph in compressed rows: arc k from u goes to head[k] with residual r[k], its reverse rev[k]
        int[] start = new int[n + 1];
        for (int u = 0; u < n; u++) start[u + 1] = start[u] + edges.get(u).size();
        int arcs = start[n];
        int[] head = new int[arcs], rev = new int[arcs];
        double[] r = new double[arcs];
        java.util.List<java.util.Map<Integer, Integer>> index = new java.util.ArrayList<>();
        for (int u = 0; u < n; u++) {
            java.util.Map<Integer, Integer> idx = new java.util.HashMap<>();
            int k = start[u];
            for (java.util.Map.Entry<Integer, double[]> e : new java.util.TreeMap<>(edges.get(u)).entrySet()) {
                head[k] = e.getKey();
                r[k] = e.getValue()[0];
                idx.put(e.getKey(), k++);
            }
            index.add(idx);
        }
        for (int u = 0; u < n; u++) for (int k = start[u]; k < start[u + 1]; k++) rev[k] = index.get(head[k]).get(u);
        int[] parentArc = new int[n];
        boolean[] seen = new boolean[n];
        ArrayDeque<Integer> q = new ArrayDeque<>();
        while (true) {
            Arrays.fill(seen, false);
            seen[s] = true;
            q.clear();
            q.add(s);
            while (!q.isEmpty() && !seen[t]) {
                int u = q.poll();
                for (int k = start[u]; k < start[u + 1]; k++) {
                    int v = head[k];
                    if (!seen[v] && r[k] > 1e-12) {
                        seen[v] = true;
                        parentArc[v] = k;
                        q.add(v);
                    }
                }
            }
            if (!seen[t]) break;
            double f = Double.POSITIVE_INFINITY;
            for (int v = t; v != s; v = head[rev[parentArc[v]]]) f = Math.min(f, r[parentArc[v]]);
            if (Double.isInfinite(f)) throw new IllegalStateException("an infinite path from source to sink");
            for (int v = t; v != s; v = head[rev[parentArc[v]]]) {
                r[parentArc[v]] -= f;
                r[rev[parentArc[v]]] += f;
            }
        }
        boolean[] b = new boolean[n - 2];
        for (int i = 0; i < n - 2; i++) b[i] = !seen[i];
        return b;
    }
}
