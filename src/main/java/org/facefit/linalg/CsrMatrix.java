package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * A sparse matrix in compressed rows (row i: {@code col[start[i] .. start[i + 1])}, columns sorted),
 * the storage of {@link SmoothedAggregation}'s levels: its smoother and residuals run along rows.
 * Immutable once built; every product allocates its result.
 */
final class CsrMatrix {
    final int rows, cols;
    final int[] start, col;
    final double[] val;

    CsrMatrix(int rows, int cols, int[] start, int[] col, double[] val) {
        this.rows = rows;
        this.cols = cols;
        this.start = start;
        this.col = col;
        this.val = val;
    }

    /** The rows of a CSC matrix (its transpose's columns). */
    static CsrMatrix of(DMatrixSparseCSC a) {
        int n = a.numRows, nz = a.col_idx[a.numCols];
        int[] start = new int[n + 1];
        for (int q = 0; q < nz; q++) start[a.nz_rows[q] + 1]++;
        for (int i = 0; i < n; i++) start[i + 1] += start[i];
        int[] fill = Arrays.copyOf(start, n), col = new int[nz];
        double[] val = new double[nz];
        for (int j = 0; j < a.numCols; j++) {
            for (int q = a.col_idx[j]; q < a.col_idx[j + 1]; q++) {
                int p = fill[a.nz_rows[q]]++;
                col[p] = j;
                val[p] = a.nz_values[q];
            }
        }
        return new CsrMatrix(n, a.numCols, start, col, val);
    }

    int nonZeros() {
        return start[rows];
    }

    /** {@code y = A x}. */
    void multiply(double[] x, double[] y) {
        for (int i = 0; i < rows; i++) {
            double s = 0;
            for (int q = start[i]; q < start[i + 1]; q++) s += val[q] * x[col[q]];
            y[i] = s;
        }
    }

    /** {@code y += A x}. */
    void multiplyAdd(double[] x, double[] y) {
        for (int i = 0; i < rows; i++) {
            double s = 0;
            for (int q = start[i]; q < start[i + 1]; q++) s += val[q] * x[col[q]];
            y[i] += s;
        }
    }

    /** {@code r = b − A x}. */
    void residual(double[] b, double[] x, double[] r) {
        for (int i = 0; i < rows; i++) {
            double s = b[i];
            for (int q = start[i]; q < start[i + 1]; q++) s -= val[q] * x[col[q]];
            r[i] = s;
        }
    }

    /** Aᵀ, its rows sorted. */
    CsrMatrix transpose() {
        int nz = nonZeros();
        int[] ts = new int[cols + 1];
        for (int q = 0; q < nz; q++) ts[col[q] + 1]++;
        for (int j = 0; j < cols; j++) ts[j + 1] += ts[j];
        int[] fill = Arrays.copyOf(ts, cols), tc = new int[nz];
        double[] tv = new double[nz];
        for (int i = 0; i < rows; i++) {
            for (int q = start[i]; q < start[i + 1]; q++) {
                int p = fill[col[q]]++;
                tc[p] = i;
                tv[p] = val[q];
            }
        }
        return new CsrMatrix(cols, rows, ts, tc, tv);
    }

    /** {@code A B} by rows with a dense accumulator (Gustavson 1978); the columns of each row sorted. */
    CsrMatrix times(CsrMatrix b) {
        if (cols != b.rows) throw new IllegalArgumentException(rows + "x" + cols + " times " + b.rows + "x" + b.cols);
        int[] mark = new int[b.cols];
        Arrays.fill(mark, -1);
        double[] acc = new double[b.cols];
        int[] rs = new int[rows + 1];
        int[] c = new int[Math.max(16, nonZeros() * 2)];
        double[] v = new double[c.length];
        int[] list = new int[b.cols];
        int nz = 0;
        for (int i = 0; i < rows; i++) {
            int len = 0;
            for (int q = start[i]; q < start[i + 1]; q++) {
                int k = col[q];
                double aik = val[q];
                for (int p = b.start[k]; p < b.start[k + 1]; p++) {
                    int j = b.col[p];
                    if (mark[j] != i) { mark[j] = i; acc[j] = 0; list[len++] = j; }
                    acc[j] += aik * b.val[p];
                }
            }
            if (nz + len > c.length) {
                int grow = Math.max(nz + len, c.length + c.length / 2);
                c = Arrays.copyOf(c, grow);
                v = Arrays.copyOf(v, grow);
            }
            Arrays.sort(list, 0, len);
            for (int t = 0; t < len; t++) { c[nz] = list[t]; v[nz++] = acc[list[t]]; }
            rs[i + 1] = nz;
        }
        return new CsrMatrix(rows, b.cols, rs, Arrays.copyOf(c, nz), Arrays.copyOf(v, nz));
    }
}
