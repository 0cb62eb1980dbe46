package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Minimum degree ordering on the quotient graph (George and Liu 1989, "The evolution of the minimum
 * degree ordering algorithm"): eliminated vertices become <em>elements</em> holding their reach
 * set, so the elimination graph is never formed explicitly; elements adjacent to a pivot are
 * absorbed into the new element, and redundant variable edges are pruned.
 *
 * <p>The degree of a variable is the approximate external degree of AMD (Amestoy, Davis and Duff
 * 1996), an upper bound updated for the pivot's reach only in time proportional to its element
 * lists; ties are broken first-in-bucket. No supervariables, aggressive absorption or multiple
 * elimination: simple, and fast enough for mesh Laplacians (see docs/benchmarks/param.md).
 */
public final class MinimumDegree implements Ordering {
    @Override
    public int[] order(DMatrixSparseCSC a) {
        return order(SymmetricGraph.of(a));
    }

    /** The ordering of a prebuilt graph. */
    public int[] order(SymmetricGraph g) {
        int n = g.n;
        int[][] vars = new int[n][];
        int[] varLen = new int[n];
        int[][] elems = new int[n][];
        int[] elemLen = new int[n];
        int[][] members = new int[n][];
        boolean[] eliminated = new boolean[n];
        boolean[] alive = new boolean[n];
        int[] degree = new int[n];
        int[] head = new int[n + 1], next = new int[n], prev = new int[n];
        Arrays.fill(head, -1);
        for (int v = 0; v < n; v++) {
            vars[v] = Arrays.copyOfRange(g.adj, g.start[v], g.start[v + 1]);
            varLen[v] = vars[v].length;
            elems[v] = new int[2];
            degree[v] = varLen[v];
            insert(head, next, prev, v, degree[v]);
        }
        int[] mark = new int[n];
        int tag = 0;
        int[] reach = new int[n];
        int[] perm = new int[n];
        int[] wTag = new int[n], wOut = new int[n];
        Arrays.fill(wTag, -1);
        int minDeg = 0;
        for (int k = 0; k < n; k++) {
            while (head[minDeg] < 0) minDeg++;
            int p = head[minDeg];
            remove(head, next, prev, p, degree[p]);
            perm[k] = p;
            eliminated[p] = true;
            // reach set of p: its variables plus the members of its elements (which are absorbed)
            tag++;
            mark[p] = tag;
            int len = 0;
            for (int q = 0; q < varLen[p]; q++) {
                int v = vars[p][q];
                if (!eliminated[v] && mark[v] != tag) { mark[v] = tag; reach[len++] = v; }
            }
            for (int q = 0; q < elemLen[p]; q++) {
                int e = elems[p][q];
                if (!alive[e]) continue;
                for (int v : members[e]) {
                    if (!eliminated[v] && mark[v] != tag) { mark[v] = tag; reach[len++] = v; }
                }
                alive[e] = false;
                members[e] = null;
            }
            members[p] = Arrays.copyOf(reach, len);
            alive[p] = true;
            vars[p] = null;
            elems[p] = null;
            int reachTag = tag;
            for (int r = 0; r < len; r++) {
                int i = reach[r];
                // elements: drop absorbed ones, add p
                int w = 0;
                int[] el = elems[i];
                for (int q = 0; q < elemLen[i]; q++) if (alive[el[q]]) el[w++] = el[q];
                if (w == el.length) el = elems[i] = Arrays.copyOf(el, 2 * w + 2);
                el[w++] = p;
                elemLen[i] = w;
                // variables: drop eliminated ones and those now reached through element p
                int[] vl = vars[i];
                w = 0;
                for (int q = 0; q < varLen[i]; q++) {
                    int v = vl[q];
                    if (!eliminated[v] && mark[v] != reachTag) vl[w++] = v;
                }
                varLen[i] = w;
            }
            // approximate external degree (Amestoy, Davis and Duff 1996, AMD): |A_i| + |L_p| − 1 +
            // Σ_{e ∈ E_i, e ≠ p} |L_e \ L_p|, where |L_e \ L_p| is found by counting down w[e]
            for (int r = 0; r < len; r++) {
                int i = reach[r];
                for (int q = 0; q < elemLen[i]; q++) {
                    int e = elems[i][q];
                    if (e == p) continue;
                    if (wTag[e] != k) { wTag[e] = k; wOut[e] = members[e].length; }
                    wOut[e]--;
                }
            }
            int remaining = n - k - 1;
            for (int r = 0; r < len; r++) {
                int i = reach[r];
                long d = varLen[i] + len - 1;
                for (int q = 0; q < elemLen[i]; q++) {
                    int e = elems[i][q];
                    if (e != p) d += wOut[e];
                }
                int nd = (int) Math.min(Math.min(d, remaining), (long) degree[i] + len);
                remove(head, next, prev, i, degree[i]);
                degree[i] = nd;
                insert(head, next, prev, i, nd);
                if (nd < minDeg) minDeg = nd;
            }
        }
        return perm;
    }

    private static void insert(int[] head, int[] next, int[] prev, int v, int d) {
        next[v] = head[d];
        prev[v] = -1;
        if (head[d] >= 0) prev[head[d]] = v;
        head[d] = v;
    }

    private static void remove(int[] head, int[] next, int[] prev, int v, int d) {
        if (prev[v] >= 0) next[prev[v]] = next[v]; else head[d] = next[v];
        if (next[v] >= 0) prev[next[v]] = prev[v];
    }
}
