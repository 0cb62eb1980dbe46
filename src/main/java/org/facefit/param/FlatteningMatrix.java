package org.facefit.param;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * The sparse matrix A of {@link Parameterizer}'s system over the unknowns (free region vertices and
 * virtual hole vertices): row r is {@code Σ_k w_rk} on the diagonal and {@code −w_rj} at each unknown
 * neighbour j (Floater 1997/2003: every free vertex the weighted combination of its neighbours). Its
 * pattern (CSC, rows sorted per column) is built once; the values are (re)assembled from the weights.
 */
final class FlatteningMatrix {
    /** Per weight entry q of {@link OneRingWeights}: its position in A's values, or -1 for a constrained neighbour. */
    final int[] entryA;
    /** Per weight entry q: the constrained index of its neighbour, or -1 for an unknown one. */
    final int[] entryC;
    /** Per unknown row: the position of its diagonal in A's values. */
    final int[] diagPos;
    final DMatrixSparseCSC a;

    /** The pattern for {@code nu} unknowns; values are set by {@link #assemble}. */
    FlatteningMatrix(OneRingWeights weights, int nu, int[] unknownIndex, int[] constrainedIndex) {
        int entries = weights.rowStart(nu);
        entryA = new int[entries];
        entryC = new int[entries];
        diagPos = new int[nu];
        int[] count = new int[nu + 1];
        for (int r = 0; r < nu; r++) {
            count[r + 1]++;
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                int j = weights.neighbor(q);
                if (unknownIndex[j] >= 0) count[unknownIndex[j] + 1]++;
            }
        }
        for (int c = 0; c < nu; c++) count[c + 1] += count[c];
        a = new DMatrixSparseCSC(nu, nu, count[nu]);
        a.nz_length = count[nu];
        System.arraycopy(count, 0, a.col_idx, 0, nu + 1);
        int[] fill = Arrays.copyOf(count, nu);
        for (int r = 0; r < nu; r++) {
            // row r pushed into each of its columns in increasing r: rows end up sorted per column
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                int j = weights.neighbor(q);
                int cu = unknownIndex[j];
                entryA[q] = -1;
                entryC[q] = constrainedIndex[j];
                if (cu >= 0) {
                    int p = fill[cu]++;
                    a.nz_rows[p] = r;
                    entryA[q] = p;
                }
            }
            int p = fill[r]++;
            a.nz_rows[p] = r;
            diagPos[r] = p;
        }
        a.indicesSorted = true;
    }

    /** Sets every row of A from the current weights. */
    void assemble(OneRingWeights weights) {
        int nu = diagPos.length;
        for (int r = 0; r < nu; r++) assembleRow(weights, r);
    }

    /** Row r of A from the current weights: {@code Σ_k w_rk} on the diagonal, {@code −w_rj} at the unknown neighbours. */
    void assembleRow(OneRingWeights weights, int r) {
        double sum = 0;
        for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
            double wq = weights.weight(q);
            sum += wq;
            if (entryA[q] >= 0) a.nz_values[entryA[q]] = -wq;
        }
        a.nz_values[diagPos[r]] = sum;
    }
}
