package org.facefit.facespace;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.ejml.data.DMatrixRMaj;
import org.ejml.dense.row.CommonOps_DDRM;
import org.ejml.dense.row.SingularOps_DDRM;
import org.ejml.dense.row.factory.DecompositionFactory_DDRM;
import org.ejml.interfaces.decomposition.SingularValueDecomposition_F64;

/**
 * Builds a {@link PcaSpace} from faces in the reference topology (Blanz and Vetter's morphable model,
 * the paper's §2). With n faces of d coordinates, the centred data X (n × d) gives the covariance
 * C = XᵀX / (n − 1). When n ≤ d the eigenvectors come from the small Gram matrix G = XXᵀ
 * (n × n): G v = σ² v gives the mode u = Xᵀv / σ with variance σ² / (n − 1); otherwise from C itself.
 * Both decompositions are EJML SVDs. Modes are kept, by decreasing variance, until they explain
 * {@code keepFraction} of the total variance; modes with variance below {@link #NULL_VARIANCE}
 * times the largest are never kept.
 */
public final class PcaBuilder {
    /** The default share of the variance the kept modes explain. */
    public static final double DEFAULT_KEEP = 0.98;
    /** Relative variance below which a mode is numerical noise. */
    public static final double NULL_VARIANCE = 1e-12;

    private PcaBuilder() {
    }

    /**
     * @param faces        whole-face flat positions, all of one vertex count
     * @param vertices     the vertices the space covers
     * @param keepFraction in (0, 1]: 1 keeps every non-null mode
     */
    public static PcaSpace build(List<double[]> faces, int[] vertices, double keepFraction) {
        if (!(keepFraction > 0 && keepFraction <= 1)) throw new IllegalArgumentException("keep fraction must be in (0, 1], got "
                + keepFraction);
        int n = faces.size(), d = 3 * vertices.length;
        if (n < 2) throw new IllegalArgumentException("a PCA space needs at least 2 faces, got " + n);
        double[] mean = new double[d];
        DMatrixRMaj x = centred(faces, vertices, mean);
        return n <= d ? fromGram(x, mean, vertices, gram(x), keepFraction) : fromCovariance(x, mean, vertices, keepFraction);
    }

    /**
     * Builds the spaces of several vertex sets of the same faces (the global set and the overlapping
     * region supports of {@link FaceSpace}), each exactly as {@link #build} would: the Gram matrix of
     * a set is the sum of the Gram matrices of its <em>cells</em> (the vertices that belong to the
     * same sets), so the shared vertices' products are computed once.
     */
    public static PcaSpace[] buildAll(List<double[]> faces, int[][] sets, double keepFraction) {
        if (!(keepFraction > 0 && keepFraction <= 1)) throw new IllegalArgumentException("keep fraction must be in (0, 1], got "
                + keepFraction);
        int n = faces.size();
        if (n < 2) throw new IllegalArgumentException("a PCA space needs at least 2 faces, got " + n);
        if (sets.length > 63) throw new IllegalArgumentException("at most 63 vertex sets, got " + sets.length);
        int nv = faces.get(0).length / 3;
        long[] mask = new long[nv];
        for (int s = 0; s < sets.length; s++) for (int v : sets[s]) mask[v] |= 1L << s;
        Map<Long, List<Integer>> cells = new LinkedHashMap<>();
        for (int v = 0; v < nv; v++) if (mask[v] != 0) cells.computeIfAbsent(mask[v], k -> new ArrayList<>()).add(v);
        List<Long> cellMasks = new ArrayList<>();
        List<DMatrixRMaj> cellGrams = new ArrayList<>();
        for (Map.Entry<Long, List<Integer>> e : cells.entrySet()) {
            int[] vs = e.getValue().stream().mapToInt(Integer::intValue).toArray();
            cellMasks.add(e.getKey());
            cellGrams.add(gram(centred(faces, vs, new double[3 * vs.length])));
        }
        PcaSpace[] out = new PcaSpace[sets.length];
        for (int s = 0; s < sets.length; s++) {
            int d = 3 * sets[s].length;
            if (n > d) {
                out[s] = build(faces, sets[s], keepFraction);
                continue;
            }
            DMatrixRMaj g = new DMatrixRMaj(n, n);
            for (int c = 0; c < cellGrams.size(); c++) {
                if ((cellMasks.get(c) & (1L << s)) != 0) CommonOps_DDRM.addEquals(g, cellGrams.get(c));
            }
            double[] mean = new double[d];
            out[s] = fromGram(centred(faces, sets[s], mean), mean, sets[s], g, keepFraction);
        }
        return out;
    }

    /** The centred data X (n × 3|vertices|) of the faces' given vertices; the mean goes into {@code mean}. */
    private static DMatrixRMaj centred(List<double[]> faces, int[] vertices, double[] mean) {
        int n = faces.size(), d = 3 * vertices.length;
        DMatrixRMaj x = new DMatrixRMaj(n, d);
        for (int f = 0; f < n; f++) {
            double[] p = faces.get(f);
            for (int i = 0; i < vertices.length; i++) {
                for (int c = 0; c < 3; c++) {
                    double v = p[3 * vertices[i] + c];
                    x.unsafe_set(f, 3 * i + c, v);
                    mean[3 * i + c] += v / n;
                }
            }
        }
        for (int f = 0; f < n; f++) for (int j = 0; j < d; j++) x.unsafe_set(f, j, x.unsafe_get(f, j) - mean[j]);
        return x;
    }

    /** Modes from the Gram matrix G = XXᵀ (n ≤ d): G v = σ² v gives u = Xᵀv / σ. */
    private static PcaSpace fromGram(DMatrixRMaj x, double[] mean, int[] vertices, DMatrixRMaj g, double keepFraction) {
        int n = x.numRows, d = x.numCols;
        DMatrixRMaj[] eig = symmetricEigen(g);
        double[] lambda = new double[n];
        for (int i = 0; i < n; i++) lambda[i] = eig[1].get(i) / (n - 1);
        int k = kept(lambda, keepFraction);
        double[][] modes = new double[k][d];
        double[] keptLambda = new double[k];
        for (int i = 0; i < k; i++) {
            keptLambda[i] = lambda[i];
            double[] u = modes[i];
            // u = Xᵀ v / σ with σ² = (n − 1) λ, the Gram eigenvalue
            double inv = 1 / Math.sqrt(lambda[i] * (n - 1));
            for (int f = 0; f < n; f++) {
                double w = eig[0].unsafe_get(f, i) * inv;
                if (w == 0) continue;
                for (int j = 0; j < d; j++) u[j] += w * x.unsafe_get(f, j);
            }
        }
        return new PcaSpace(vertices, mean, modes, keptLambda, total(lambda), n);
    }

    /** Modes from the covariance C = XᵀX / (n − 1) (n > d). */
    private static PcaSpace fromCovariance(DMatrixRMaj x, double[] mean, int[] vertices, double keepFraction) {
        int n = x.numRows, d = x.numCols;
        DMatrixRMaj c = new DMatrixRMaj(d, d);
        CommonOps_DDRM.multTransA(x, x, c);
        DMatrixRMaj[] eig = symmetricEigen(c);
        double[] lambda = new double[d];
        for (int i = 0; i < d; i++) lambda[i] = eig[1].get(i) / (n - 1);
        int k = kept(lambda, keepFraction);
        double[][] modes = new double[k][d];
        double[] keptLambda = new double[k];
        for (int i = 0; i < k; i++) {
            keptLambda[i] = lambda[i];
            for (int j = 0; j < d; j++) modes[i][j] = eig[0].unsafe_get(j, i);
        }
        return new PcaSpace(vertices, mean, modes, keptLambda, total(lambda), n);
    }

    private static double total(double[] lambda) {
        double total = 0;
        for (double l : lambda) total += Math.max(0, l);
        return total;
    }

    /** Modes kept by decreasing variance until they explain the keep fraction; never null modes. */
    private static int kept(double[] lambda, double keepFraction) {
        double total = total(lambda);
        int k = 0;
        double acc = 0;
        while (k < lambda.length && lambda[k] > NULL_VARIANCE * lambda[0] && (k == 0 || acc < keepFraction * total * (1 - 1e-12))) {
            acc += lambda[k];
            k++;
        }
        return k;
    }

    /**
     * The Gram matrix XXᵀ of the rows of x: only the upper triangle is computed (then mirrored), each
     * entry as four interleaved partial sums, which the JIT keeps in flight together.
     */
    static DMatrixRMaj gram(DMatrixRMaj x) {
        int n = x.numRows, d = x.numCols;
        double[] a = x.data;
        DMatrixRMaj g = new DMatrixRMaj(n, n);
        for (int f = 0; f < n; f++) {
            int rf = f * d;
            for (int h = f; h < n; h++) {
                int rh = h * d, j = 0;
                double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
                for (; j + 4 <= d; j += 4) {
                    s0 += a[rf + j] * a[rh + j];
                    s1 += a[rf + j + 1] * a[rh + j + 1];
                    s2 += a[rf + j + 2] * a[rh + j + 2];
                    s3 += a[rf + j + 3] * a[rh + j + 3];
                }
                for (; j < d; j++) s0 += a[rf + j] * a[rh + j];
                double v = (s0 + s1) + (s2 + s3);
                g.unsafe_set(f, h, v);
                g.unsafe_set(h, f, v);
            }
        }
        return g;
    }

    /** Eigenvectors (columns) and eigenvalues (a column vector), descending, of a symmetric positive semi-definite matrix. */
    private static DMatrixRMaj[] symmetricEigen(DMatrixRMaj a) {
        SingularValueDecomposition_F64<DMatrixRMaj> svd = DecompositionFactory_DDRM.svd(a.numRows, a.numCols, true, false, false);
        if (!svd.decompose(a.copy())) throw new IllegalStateException("SVD did not converge");
        DMatrixRMaj u = svd.getU(null, false);
        DMatrixRMaj w = svd.getW(null);
        SingularOps_DDRM.descendingOrder(u, false, w, null, false);
        DMatrixRMaj values = new DMatrixRMaj(a.numRows, 1);
        for (int i = 0; i < a.numRows; i++) values.set(i, w.get(i, i));
        return new DMatrixRMaj[] {u, values};
    }
}
