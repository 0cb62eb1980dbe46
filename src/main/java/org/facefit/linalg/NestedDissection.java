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
    /** From this many vertices the two sides of the first separator are ordered on two threads. */
    private static final int PARALLEL_SIZE = 20_000;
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
        int n = g.n;
        Work w = new Work(g, new int[n], new int[n], new int[n], 0);
        int[] verts = new int[n];
        for (int i = 0; i < n; i++) verts[i] = i;
        dissect(w, verts, 0, n, 0);
        return w.perm;
    }

    /**
     * The arrays of one thread's dissection. perm, part and level are shared by the threads (each
     * writes only the vertices and positions of its own parts, and its tags are its own); the
     * breadth-first queue and the scratch list are the thread's.
     */
    private static final class Work {
        final SymmetricGraph g;
        final int[] perm, part, level, queue, high;
        int tag, last, maxLevel;

        Work(SymmetricGraph g, int[] perm, int[] part, int[] level, int firstTag) {
            this.g = g;
            this.perm = perm;
            this.part = part;
            this.level = level;
            queue = new int[g.n];
            high = new int[g.n];
            tag = firstTag;
        }
    }

    /**
     * Orders verts[from, to) into perm[from, to): the two sides go first, where the rearranged
     * verts has them, the separator last; the first split of a large graph sends its second side
     * to a thread of the common pool.
     */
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
        if (depth == 0 && m >= PARALLEL_SIZE && Jobs.parallel()) {
            Work other = new Work(w.g, w.perm, w.part, w.level, Integer.MIN_VALUE / 2);
            int lo = lowEnd;
            Jobs.both(() -> dissect(w, verts, from, lo, depth + 1), () -> dissect(other, verts, lo, highEnd, depth + 1));
        } else {
            dissect(w, verts, from, lowEnd, depth + 1);
            dissect(w, verts, lowEnd, highEnd, depth + 1);
        }
        System.arraycopy(verts, highEnd, w.perm, highEnd, to - highEnd);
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
            System.arraycopy(verts, from, w.perm, from, m);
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
        for (int k = 0; k < m; k++) w.perm[from + k] = verts[from + local[k]];
    }
}
