package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Nested dissection on the graph of {@code A + Aᵀ} (George 1973; George and Liu, "Computer Solution
 * of Large Sparse Positive Definite Systems", 1981, ch. 8): a part of the graph is split by a
 * breadth-first level set from a pseudo-peripheral vertex, the level that best balances the two
 * sides against its own size; the two sides are ordered first (recursively), the separator last,
 * so the factor's fill stays inside the blocks and the separators become the dense fronts of
 * {@link SupernodalLu}. Parts of at most {@link #leafSize()} vertices are ordered by
 * {@link MinimumDegree}. Disconnected parts are ordered component by component.
 *
 * <p>For the planar-like vertex graphs of surface meshes the level sets are the short curves
 * across the mesh that planar separators promise (Lipton and Tarjan 1979), found in
 * O(n log n) overall.
 */
public final class NestedDissection implements Ordering {
    private static final int MAX_DEPTH = 60;
    private final int leafSize;

    /** Leaves of 128 vertices. */
    public NestedDissection() {
        this(128);
    }

    public NestedDissection(int leafSize) {
        if (leafSize < 1) throw new IllegalArgumentException("leafSize must be positive: " + leafSize);
        this.leafSize = leafSize;
    }

    public int leafSize() { return leafSize; }

    @Override
    public int[] order(DMatrixSparseCSC a) {
        return order(SymmetricGraph.of(a));
    }

    /** The ordering of a prebuilt graph. */
    public int[] order(SymmetricGraph g) {
        Work w = new Work(g);
        int[] verts = new int[g.n];
        for (int i = 0; i < g.n; i++) verts[i] = i;
        dissect(w, verts, 0, g.n, 0);
        return w.perm;
    }

    private static final class Work {
        final SymmetricGraph g;
        final int[] perm, part, level, queue, high;
        int cursor, tag, last, maxLevel;

        Work(SymmetricGraph g) {
            this.g = g;
            int n = g.n;
            perm = new int[n];
            part = new int[n];
            level = new int[n];
            queue = new int[n];
            high = new int[n];
        }
    }

    /** Orders verts[from, to) into the permutation. */
    private void dissect(Work w, int[] verts, int from, int to, int depth) {
        int m = to - from;
        if (m <= leafSize || depth > MAX_DEPTH) {
            leaf(w, verts, from, to);
            return;
        }
        int t = ++w.tag;
        for (int k = from; k < to; k++) { w.part[verts[k]] = t; w.level[verts[k]] = -1; }
        int reached = bfs(w, verts[from], t);
        if (reached < m) {
            // disconnected: the reached component first, then the rest
            int split = from;
            for (int k = from; k < to; k++) {
                int v = verts[k];
                if (w.level[v] >= 0) { verts[k] = verts[split]; verts[split++] = v; }
            }
            dissect(w, verts, from, split, depth + 1);
            dissect(w, verts, split, to, depth + 1);
            return;
        }
        int far = w.last;
        for (int k = from; k < to; k++) w.level[verts[k]] = -1;
        bfs(w, far, t);
        int levels = w.maxLevel + 1;
        if (levels < 3) {
            leaf(w, verts, from, to);
            return;
        }
        int[] count = new int[levels];
        for (int k = from; k < to; k++) count[w.level[verts[k]]]++;
        int sep = chooseLevel(count, m);
        // the separator is level sep, less the vertices that touch no vertex beyond it
        int[] tmp = new int[count[sep]];
        int ns = 0, lowEnd = from, nh = 0;
        for (int k = from; k < to; k++) {
            int v = verts[k];
            int lv = w.level[v];
            if (lv < sep) verts[lowEnd++] = v;
            else if (lv > sep) w.high[nh++] = v;
            else if (touchesBeyond(w, v, t, sep)) tmp[ns++] = v;
            else verts[lowEnd++] = v;
        }
        System.arraycopy(w.high, 0, verts, lowEnd, nh);
        int highEnd = lowEnd + nh;
        System.arraycopy(tmp, 0, verts, highEnd, ns);
        dissect(w, verts, from, lowEnd, depth + 1);
        dissect(w, verts, lowEnd, highEnd, depth + 1);
        for (int k = highEnd; k < to; k++) w.perm[w.cursor++] = verts[k];
    }

    /** Breadth-first levels from s within the part tagged t; returns how many vertices it reached. */
    private static int bfs(Work w, int s, int t) {
        SymmetricGraph g = w.g;
        int head = 0, tail = 0;
        w.queue[tail++] = s;
        w.level[s] = 0;
        while (head < tail) {
            int v = w.queue[head++];
            int lv = w.level[v] + 1;
            for (int p = g.start[v]; p < g.start[v + 1]; p++) {
                int u = g.adj[p];
                if (w.part[u] == t && w.level[u] < 0) { w.level[u] = lv; w.queue[tail++] = u; }
            }
        }
        w.last = w.queue[tail - 1];
        w.maxLevel = w.level[w.last];
        return tail;
    }

    private static boolean touchesBeyond(Work w, int v, int t, int sep) {
        SymmetricGraph g = w.g;
        for (int p = g.start[v]; p < g.start[v + 1]; p++) {
            int u = g.adj[p];
            if (w.part[u] == t && w.level[u] > sep) return true;
        }
        return false;
    }

    /**
     * The level with the smallest ratio of its size to the smaller side, among the levels that
     * leave at least a fifth of the part on either side (any inner level if none does).
     */
    static int chooseLevel(int[] count, int m) {
        int best = -1, bestBalanced = -1;
        double ratio = Double.POSITIVE_INFINITY, ratioBalanced = Double.POSITIVE_INFINITY;
        int below = count[0];
        for (int l = 1; l < count.length - 1; l++) {
            int above = m - below - count[l];
            double r = count[l] / (double) Math.min(below, above);
            if (r < ratio) { ratio = r; best = l; }
            if (Math.min(below, above) >= m / 5 && r < ratioBalanced) { ratioBalanced = r; bestBalanced = l; }
            below += count[l];
        }
        return bestBalanced >= 0 ? bestBalanced : best;
    }

    /** Minimum degree on the subgraph induced by verts[from, to). */
    private static void leaf(Work w, int[] verts, int from, int to) {
        int m = to - from;
        if (m <= 2) {
            for (int k = from; k < to; k++) w.perm[w.cursor++] = verts[k];
            return;
        }
        int t = ++w.tag;
        SymmetricGraph g = w.g;
        for (int k = from; k < to; k++) { w.part[verts[k]] = t; w.level[verts[k]] = k - from; }
        int[] start = new int[m + 1];
        int nz = 0;
        for (int k = from; k < to; k++) {
            int v = verts[k];
            for (int p = g.start[v]; p < g.start[v + 1]; p++) if (w.part[g.adj[p]] == t) nz++;
        }
        int[] adj = new int[nz];
        nz = 0;
        for (int k = from; k < to; k++) {
            int v = verts[k];
            start[k - from] = nz;
            for (int p = g.start[v]; p < g.start[v + 1]; p++) if (w.part[g.adj[p]] == t) adj[nz++] = w.level[g.adj[p]];
            Arrays.sort(adj, start[k - from], nz);
        }
        start[m] = nz;
        int[] local = new MinimumDegree().order(SymmetricGraph.of(m, start, adj));
        for (int k = 0; k < m; k++) w.perm[w.cursor++] = verts[from + local[k]];
    }
}
