package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Reverse Cuthill–McKee: breadth-first search from a pseudo-peripheral vertex (George–Liu), visiting
 * neighbours by increasing degree, then reversed. Reduces the bandwidth (profile) and so the fill of
 * a banded Cholesky; a fair, cheap ordering for strip-like meshes.
 */
public final class ReverseCuthillMcKee implements Ordering {
    @Override
    public int[] order(DMatrixSparseCSC a) {
        return order(SymmetricGraph.of(a));
    }

    /** The ordering of a prebuilt graph. */
    public int[] order(SymmetricGraph g) {
        int n = g.n;
        int[] perm = new int[n];
        boolean[] visited = new boolean[n];
        int[] dist = new int[n];
        Arrays.fill(dist, -1);
        int[] queue = new int[n];
        int filled = 0;
        for (int s = 0; s < n; s++) {
            if (visited[s]) continue;
            int root = pseudoPeripheral(g, s, dist, queue);
            int head = filled;
            perm[filled++] = root;
            visited[root] = true;
            while (head < filled) {
                int v = perm[head++];
                int from = filled;
                for (int p = g.start[v]; p < g.start[v + 1]; p++) {
                    int u = g.adj[p];
                    if (!visited[u]) { visited[u] = true; perm[filled++] = u; }
                }
                sortByDegree(g, perm, from, filled);
            }
        }
        for (int i = 0, j = n - 1; i < j; i++, j--) { int t = perm[i]; perm[i] = perm[j]; perm[j] = t; }
        return perm;
    }

    private static void sortByDegree(SymmetricGraph g, int[] a, int from, int to) {
        for (int i = from + 1; i < to; i++) {
            int v = a[i], dv = g.degree(v), j = i - 1;
            while (j >= from && g.degree(a[j]) > dv) { a[j + 1] = a[j]; j--; }
            a[j + 1] = v;
        }
    }

    /** George–Liu: repeat BFS from a vertex of minimum degree in the last level while depth grows. */
    private static int pseudoPeripheral(SymmetricGraph g, int s, int[] dist, int[] queue) {
        int root = s;
        int depth = -1;
        int tail = 0;
        for (int iter = 0; iter < 10; iter++) {
            for (int k = 0; k < tail; k++) dist[queue[k]] = -1;
            int head = 0;
            tail = 0;
            queue[tail++] = root;
            dist[root] = 0;
            int maxd = 0;
            while (head < tail) {
                int v = queue[head++];
                for (int p = g.start[v]; p < g.start[v + 1]; p++) {
                    int u = g.adj[p];
                    if (dist[u] < 0) { dist[u] = dist[v] + 1; maxd = Math.max(maxd, dist[u]); queue[tail++] = u; }
                }
            }
            if (maxd <= depth) break;
            depth = maxd;
            int best = -1;
            for (int k = 0; k < tail; k++) {
                int v = queue[k];
                if (dist[v] == maxd && (best < 0 || g.degree(v) < g.degree(best))) best = v;
            }
            if (best == root) break;
            root = best;
        }
        for (int k = 0; k < tail; k++) dist[queue[k]] = -1;
        return root;
    }
}
