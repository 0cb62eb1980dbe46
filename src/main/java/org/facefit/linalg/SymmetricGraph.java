package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * The adjacency graph of the pattern of {@code A + Aᵀ} without self loops, in compressed rows:
 * the neighbours of vertex v are {@code adj[start[v] .. start[v+1])}, sorted, without duplicates.
 */
public final class SymmetricGraph {
    final int n;
    final int[] start;
    final int[] adj;

    private SymmetricGraph(int n, int[] start, int[] adj) {
        this.n = n;
        this.start = start;
        this.adj = adj;
    }

    /** Builds the graph of a square matrix. */
    public static SymmetricGraph of(DMatrixSparseCSC a) {
        if (a.numRows != a.numCols) {
            throw new IllegalArgumentException("matrix must be square, is " + a.numRows + " by " + a.numCols);
        }
        int n = a.numCols;
        int[] count = new int[n];
        for (int j = 0; j < n; j++) {
            for (int p = a.col_idx[j]; p < a.col_idx[j + 1]; p++) {
                int i = a.nz_rows[p];
                if (i != j) { count[i]++; count[j]++; }
            }
        }
        int[] start = new int[n + 1];
        for (int i = 0; i < n; i++) start[i + 1] = start[i] + count[i];
        int[] raw = new int[start[n]];
        int[] fill = Arrays.copyOf(start, n);
        for (int j = 0; j < n; j++) {
            for (int p = a.col_idx[j]; p < a.col_idx[j + 1]; p++) {
                int i = a.nz_rows[p];
                if (i != j) { raw[fill[i]++] = j; raw[fill[j]++] = i; }
            }
        }
        // sort and deduplicate each row
        int[] outStart = new int[n + 1];
        int w = 0;
        for (int v = 0; v < n; v++) {
            Arrays.sort(raw, start[v], start[v + 1]);
            outStart[v] = w;
            int last = -1;
            for (int p = start[v]; p < start[v + 1]; p++) {
                if (raw[p] != last) { raw[w++] = raw[p]; last = raw[p]; }
            }
        }
        outStart[n] = w;
        return new SymmetricGraph(n, outStart, Arrays.copyOf(raw, w));
    }

    /** A graph from compressed rows that are already sorted, symmetric and free of self loops (not checked). */
    static SymmetricGraph of(int n, int[] start, int[] adj) {
        return new SymmetricGraph(n, start, adj);
    }

    public int size() { return n; }
    public int degree(int v) { return start[v + 1] - start[v]; }
}
