package org.facefit.deform;

import java.util.Arrays;
import java.util.Objects;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.ejml.sparse.csc.CommonOps_DSCC;
import org.ejml.sparse.csc.decomposition.chol.CholeskyUpLooking_DSCC;
import org.facefit.linalg.GeometricNestedDissection;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.Ordering;
import org.facefit.linalg.ReverseCuthillMcKee;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * Laplacian surface editing of a region of interest (Sorkine et al. 2004, "Laplacian surface
 * editing"; Botsch &amp; Sorkine 2008, "On linear variational surface deformation methods"), the
 * deformation half of FaceFit's template feedback (paper §4.4).
 *
 * <p>Unknowns: the displacements d of the region's free vertices (region vertices that are neither
 * handles nor on its fixed ring). Handles are hard constraints with given displacements and are
 * eliminated; the fixed ring and everything outside the region do not move. The energy is
 * <pre>   E(d) = Σ_{i ∈ region} ‖ d_i − Σ_j w_ij d_j ‖²,   Σ_j w_ij = 1,</pre>
 * i.e. ‖L(x) − δ‖² with δ = L(x_rest): the rest Laplacian coordinates are kept in the least-squares
 * sense (static δ, so large rotations are not compensated; template drags are small). With rows for
 * every region vertex (the handles' and the fixed ring's own rows included) the system is
 * overdetermined and its normal equations AᵀA d_f = −AᵀB d_h are a bi-Laplacian system: smooth
 * (C¹-like) at the handles rather than the kinks of a harmonic interpolant.
 *
 * <p>Weights w_ij, normalised per row: {@link Weights#UNIFORM} 1/deg, or {@link Weights#COTANGENT}
 * (cot α + cot β over the edge's opposite angles; negative edge weights, from obtuse triangles, are
 * clamped to zero and a row left without weight falls back to uniform).
 *
 * <p>The matrix AᵀA is SPD and depends only on the rest mesh, the region and the handle set, so
 * {@link #precompute} orders the unknowns ONCE (geometric nested dissection,
 * {@link GeometricNestedDissection}; the unknowns are renumbered in that order so that EJML's
 * up-looking Cholesky runs without a permutation of its own — EJML issue 207) and factors it ONCE.
 * A drag step is a sparse right-hand side product and one forward and one backward substitution
 * through L for the three coordinates together (the solve is bound by reading L, so one pass for
 * x, y, z instead of three; this is why the factor is kept here rather than in
 * {@code org.facefit.linalg.SparseSolver}, whose multi-column solve passes over L per column).
 * Calling order: 1. {@link #precompute}, 2. {@link #solve} or
 * {@link #solveInto} per drag step. Not thread-safe.
 */
public final class LaplacianDeformer {
    public enum Weights { UNIFORM, COTANGENT }

    /** Smallest cotangent edge weight of the harmonic energy (obtuse pairs would give ≤ 0). */
    public static final double HARMONIC_WEIGHT_FLOOR = 1e-8;

    /**
     * {@link #LEAST_SQUARES}: the Laplacian least squares above (bi-Laplacian normal equations, the
     * default). {@link #HARMONIC}: the Dirichlet energy Σ_edges w_ij ‖d_i − d_j‖² with symmetric
     * (unnormalised) weights, i.e. L d = 0 on the free vertices — a 1-ring system with about a
     * third of the factor's fill (docs/benchmarks/template.md), cheaper, but only C⁰ at the handles.
     */
    public enum Energy { LEAST_SQUARES, HARMONIC }

    /** Fill-reducing ordering of the unknowns (org.facefit.linalg). */
    public enum Fill { NESTED_DISSECTION, MINIMUM_DEGREE, REVERSE_CUTHILL_MCKEE }

    private final Weights weights;
    private Fill fill = Fill.NESTED_DISSECTION;
    private Energy energy = Energy.LEAST_SQUARES;
    private double[] rest;          // #V by 3 positions at precompute
    private int vertexCount;
    private int[] handles;          // handle vertex ids, in the caller's order
    private int[] freeVertices;     // free vertex ids, local index order
    private int[] fixedVertices;
    private DMatrixSparseCSC rhsOp; // nf by nh: −AᵀB
    private DMatrixSparseCSC factor; // Cholesky L of AᵀA (unknowns already in fill-reducing order)
    private int[] diag;             // position of L(j, j) in column j
    private double[] work;          // nf by 3, interleaved x y z
    private double[][] dh;

    public LaplacianDeformer() { this(Weights.COTANGENT); }

    public LaplacianDeformer(Weights weights) { this.weights = Objects.requireNonNull(weights, "weights"); }

    public Weights weights() { return weights; }

    /** Chooses the ordering used by the next {@link #precompute} (default nested dissection). */
    public LaplacianDeformer fill(Fill f) {
        this.fill = Objects.requireNonNull(f, "fill");
        return this;
    }

    public Fill fill() { return fill; }

    /** Chooses the energy used by the next {@link #precompute} (default least squares). */
    public LaplacianDeformer energy(Energy e) {
        this.energy = Objects.requireNonNull(e, "energy");
        return this;
    }

    public Energy energy() { return energy; }

    /** {@link #precompute(Mesh, MeshTopology, RegionOfInterest, int[])} building the topology. */
    public void precompute(Mesh mesh, RegionOfInterest roi, int[] handleVertices) {
        precompute(mesh, MeshTopology.of(mesh), roi, handleVertices);
    }

    /**
     * Builds and factors the system for the mesh's current positions (kept as the rest shape).
     *
     * @param handleVertices distinct region vertices whose positions {@link #solve} will prescribe;
     *                       a handle on the fixed ring stays a handle
     * @throws IllegalArgumentException if a handle is outside the region or repeated
     * @throws IllegalStateException if the factorization fails (a free part with no constraint)
     */
    public void precompute(Mesh mesh, MeshTopology topo, RegionOfInterest roi, int[] handleVertices) {
        int n = mesh.vertexCount();
        if (roi.meshVertexCount() != n || topo.vertexCount() != n) throw new IllegalArgumentException(
                "region of interest or topology belongs to another mesh");
        this.rest = null; // not usable until precompute completes
        this.vertexCount = n;
        double[] restShape = mesh.positions().clone();
        this.handles = handleVertices.clone();
        int[] hIndex = new int[n], fIndex = new int[n];
        Arrays.fill(hIndex, -1);
        Arrays.fill(fIndex, -1);
        for (int i = 0; i < handles.length; i++) {
            int v = handles[i];
            if (!roi.contains(v)) throw new IllegalArgumentException("handle vertex " + v + " is outside the region of interest");
            if (hIndex[v] >= 0) throw new IllegalArgumentException("handle vertex " + v + " is given twice");
            hIndex[v] = i;
        }
        boolean[] fixed = new boolean[n];
        int[] fx = roi.fixed();
        for (int v : fx) fixed[v] = true;
        fixedVertices = Arrays.stream(fx).filter(v -> hIndex[v] < 0).toArray();
        int[] region = roi.vertices();
        int nf = 0;
        int[] fv = new int[region.length];
        for (int v : region) if (hIndex[v] < 0 && !fixed[v]) { fIndex[v] = nf; fv[nf++] = v; }
        freeVertices = Arrays.copyOf(fv, nf);
        int nh = handles.length;

        // natural numbering first, to compute the fill-reducing ordering from the pattern of AᵀA
        DMatrixSparseCSC[] sys = build(mesh, topo, region, fIndex, hIndex, nf, nh);
        if (nf > 0) {
            double[] coords = new double[3 * nf];
            for (int i = 0; i < nf; i++) System.arraycopy(restShape, 3 * freeVertices[i], coords, 3 * i, 3);
            Ordering ordering = switch (fill) {
                case NESTED_DISSECTION -> new GeometricNestedDissection(coords, 3);
                case MINIMUM_DEGREE -> new MinimumDegree();
                case REVERSE_CUTHILL_MCKEE -> new ReverseCuthillMcKee();
            };
            int[] perm = ordering.order(sys[0]);
            // renumber the unknowns in that order and build again: EJML then factors with no
            // permutation of its own (its permutation path has a known bug, EJML issue 207)
            int[] ordered = new int[nf];
            for (int k = 0; k < nf; k++) ordered[k] = freeVertices[perm[k]];
            freeVertices = ordered;
            for (int k = 0; k < nf; k++) fIndex[ordered[k]] = k;
            sys = build(mesh, topo, region, fIndex, hIndex, nf, nh);
            CholeskyUpLooking_DSCC chol = new CholeskyUpLooking_DSCC();
            if (!chol.decompose(sys[0])) throw new IllegalStateException(
                    "Laplacian system is not positive definite (a free part of the region touches no constraint?)");
            factor = chol.getL();
            diag = new int[nf];
            for (int j = 0; j < nf; j++) {
                diag[j] = -1;
                for (int q = factor.col_idx[j]; q < factor.col_idx[j + 1]; q++) if (factor.nz_rows[q] == j) diag[j] = q;
                if (diag[j] < 0 || !(factor.nz_values[diag[j]] > 0)) throw new IllegalStateException(
                        "Cholesky factor has no positive diagonal in column " + j);
            }
        } else {
            factor = null;
            diag = new int[0];
        }
        rhsOp = sys[1];
        work = new double[3 * nf];
        dh = new double[3][nh];
        this.rest = restShape;
    }

    /** {AᵀA, −AᵀB}: rows = region vertices, A's columns = free unknowns, B's = handles. */
    private DMatrixSparseCSC[] build(Mesh mesh, MeshTopology topo, int[] region, int[] fIndex, int[] hIndex, int nf, int nh) {
        if (energy == Energy.HARMONIC) return buildHarmonic(mesh, topo, fIndex, hIndex, nf, nh);
        DMatrixSparseTriplet ta = new DMatrixSparseTriplet(region.length, nf, region.length * 8);
        DMatrixSparseTriplet tb = new DMatrixSparseTriplet(region.length, nh, nh * 8 + 1);
        double[] wbuf = new double[64];
        for (int r = 0; r < region.length; r++) {
            int v = region[r];
            int deg = topo.degree(v);
            if (wbuf.length < deg) wbuf = new double[deg];
            rowWeights(mesh, topo, v, wbuf);
            add(ta, tb, r, v, 1.0, fIndex, hIndex);
            for (int j = 0; j < deg; j++) add(ta, tb, r, topo.neighbor(v, j), -wbuf[j], fIndex, hIndex);
        }
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(ta, (DMatrixSparseCSC) null);
        DMatrixSparseCSC b = DConvertMatrixStruct.convert(tb, (DMatrixSparseCSC) null);
        DMatrixSparseCSC at = CommonOps_DSCC.transpose(a, null, null);
        DMatrixSparseCSC ata = CommonOps_DSCC.mult(at, a, null);
        DMatrixSparseCSC atb = CommonOps_DSCC.mult(at, b, null);
        CommonOps_DSCC.scale(-1, atb, atb);
        return new DMatrixSparseCSC[] {ata, atb};
    }

    /** {K_ff, −K_fh} of the symmetric Laplacian K (rows: free vertices). */
    private DMatrixSparseCSC[] buildHarmonic(Mesh mesh, MeshTopology topo, int[] fIndex, int[] hIndex, int nf, int nh) {
        DMatrixSparseTriplet tk = new DMatrixSparseTriplet(nf, nf, nf * 7);
        DMatrixSparseTriplet tb = new DMatrixSparseTriplet(nf, nh, nh * 8 + 1);
        double[] wbuf = new double[64];
        for (int i = 0; i < freeVertices.length; i++) {
            int v = freeVertices[i];
            int deg = topo.degree(v);
            if (wbuf.length < deg) wbuf = new double[deg];
            edgeWeights(mesh, topo, v, wbuf);
            double sum = 0;
            for (int j = 0; j < deg; j++) {
                int u = topo.neighbor(v, j);
                sum += wbuf[j];
                if (fIndex[u] >= 0) tk.addItem(fIndex[v], fIndex[u], -wbuf[j]);
                else if (hIndex[u] >= 0) tb.addItem(fIndex[v], hIndex[u], wbuf[j]); // −K_fh
            }
            tk.addItem(fIndex[v], fIndex[v], sum);
        }
        return new DMatrixSparseCSC[] {DConvertMatrixStruct.convert(tk, (DMatrixSparseCSC) null),
                DConvertMatrixStruct.convert(tb, (DMatrixSparseCSC) null)};
    }

    private static void add(DMatrixSparseTriplet ta, DMatrixSparseTriplet tb, int row, int v, double val, int[] fIndex, int[] hIndex) {
        if (fIndex[v] >= 0) ta.addItem(row, fIndex[v], val);
        else if (hIndex[v] >= 0) tb.addItem(row, hIndex[v], val);
        // fixed and outside vertices have zero displacement: no term
    }

    /** Normalised weights of v's one-ring (sum 1), in the order of {@code topo.neighbor(v, j)}. */
    private void rowWeights(Mesh mesh, MeshTopology topo, int v, double[] out) {
        int deg = topo.degree(v);
        edgeWeights(mesh, topo, v, out);
        double sum = 0;
        for (int j = 0; j < deg; j++) sum += out[j];
        for (int j = 0; j < deg; j++) out[j] /= sum;
    }

    /**
     * Symmetric edge weights of v's one-ring: 1 (uniform) or the clamped cotangent sum
     * (cot α + cot β)/2; for least squares a vertex whose cotangent weights all vanish falls back
     * to uniform (its row is normalised anyway), for the harmonic energy each weight is floored at
     * {@link #HARMONIC_WEIGHT_FLOOR} so that the matrix stays symmetric.
     */
    private void edgeWeights(Mesh mesh, MeshTopology topo, int v, double[] out) {
        int deg = topo.degree(v);
        double sum = 0;
        if (weights == Weights.COTANGENT) {
            double[] p = mesh.positions();
            for (int j = 0; j < deg; j++) {
                int u = topo.neighbor(v, j);
                double w = 0;
                for (int k = 0; k < topo.vertexTriangleCount(v); k++) {
                    int t = topo.vertexTriangle(v, k);
                    int a = mesh.vertex(t, 0), b = mesh.vertex(t, 1), c = mesh.vertex(t, 2);
                    int o;
                    if ((a == v && b == u) || (a == u && b == v)) o = c;
                    else if ((b == v && c == u) || (b == u && c == v)) o = a;
                    else if ((c == v && a == u) || (c == u && a == v)) o = b;
                    else continue;
                    w += 0.5 * cot(p, o, v, u);
                }
                // harmonic: a tiny floor instead of the uniform fallback keeps K symmetric and SPD
                out[j] = Math.max(w, energy == Energy.HARMONIC ? HARMONIC_WEIGHT_FLOOR : 0);
                sum += out[j];
            }
        }
        if (!(sum > 1e-12)) Arrays.fill(out, 0, deg, 1.0);
    }

    /** Cotangent of the angle at o in triangle (o, a, b). */
    private static double cot(double[] p, int o, int a, int b) {
        double ux = p[3 * a] - p[3 * o], uy = p[3 * a + 1] - p[3 * o + 1], uz = p[3 * a + 2] - p[3 * o + 2];
        double vx = p[3 * b] - p[3 * o], vy = p[3 * b + 1] - p[3 * o + 1], vz = p[3 * b + 2] - p[3 * o + 2];
        double dot = ux * vx + uy * vy + uz * vz;
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        double cross = Math.sqrt(cx * cx + cy * cy + cz * cz);
        return cross > 1e-300 ? dot / cross : 0;
    }

    /**
     * L Lᵀ x = b for the three coordinates at once (x interleaved): one pass over the factor
     * forward and one backward, instead of two per coordinate — the solve is bound by reading L.
     */
    private void substitute(double[] x) {
        int n = diag.length;
        int[] cols = factor.col_idx, rows = factor.nz_rows;
        double[] vals = factor.nz_values;
        for (int j = 0; j < n; j++) {
            int dj = diag[j];
            double inv = 1 / vals[dj];
            double x0 = x[3 * j] * inv, x1 = x[3 * j + 1] * inv, x2 = x[3 * j + 2] * inv;
            x[3 * j] = x0;
            x[3 * j + 1] = x1;
            x[3 * j + 2] = x2;
            for (int q = cols[j]; q < cols[j + 1]; q++) {
                if (q == dj) continue;
                int r = 3 * rows[q];
                double l = vals[q];
                x[r] -= l * x0;
                x[r + 1] -= l * x1;
                x[r + 2] -= l * x2;
            }
        }
        for (int j = n - 1; j >= 0; j--) {
            int dj = diag[j];
            double s0 = x[3 * j], s1 = x[3 * j + 1], s2 = x[3 * j + 2];
            for (int q = cols[j]; q < cols[j + 1]; q++) {
                if (q == dj) continue;
                int r = 3 * rows[q];
                double l = vals[q];
                s0 -= l * x[r];
                s1 -= l * x[r + 1];
                s2 -= l * x[r + 2];
            }
            double inv = 1 / vals[dj];
            x[3 * j] = s0 * inv;
            x[3 * j + 1] = s1 * inv;
            x[3 * j + 2] = s2 * inv;
        }
    }

    /** Number of free unknowns (per coordinate). */
    public int freeCount() { return freeVertices.length; }
    /** Handle vertex ids in the order {@link #solve} expects their targets (a copy). */
    public int[] handles() { return handles.clone(); }
    /** Nonzeros of the Cholesky factor (for benchmarks). */
    public long factorNonZeros() { return factor == null ? 0 : factor.nz_length; }

    /**
     * New positions of all vertices for handle targets (#H by 3, in the order of the handles given
     * to {@link #precompute}): a fresh #V by 3 array, the rest shape outside the region.
     */
    public double[] solve(double[] handleTargets) {
        if (rest == null) throw new IllegalStateException("precompute first");
        double[] out = rest.clone();
        solveInto(handleTargets, out);
        return out;
    }

    /**
     * Writes the region's new positions (handles = targets, free vertices = rest + solved
     * displacement, fixed ring = rest) into {@code dest} (#V by 3, e.g. the mesh's live positions);
     * vertices outside the region are not touched.
     */
    public void solveInto(double[] handleTargets, double[] dest) {
        if (rest == null) throw new IllegalStateException("precompute first");
        int nh = handles.length;
        if (handleTargets.length != 3 * nh) throw new IllegalArgumentException("expected " + nh + " handle targets (#H by 3), got "
                + handleTargets.length + " values");
        if (dest.length != 3 * vertexCount) throw new IllegalArgumentException("destination is not #V by 3");
        for (int i = 0; i < nh; i++) {
            int v = handles[i];
            for (int k = 0; k < 3; k++) dh[k][i] = handleTargets[3 * i + k] - rest[3 * v + k];
        }
        int nf = freeVertices.length;
        if (nf > 0) {
            double[] x = work;
            Arrays.fill(x, 0);
            int[] colIdx = rhsOp.col_idx, rows = rhsOp.nz_rows;
            double[] vals = rhsOp.nz_values;
            for (int j = 0; j < nh; j++) {
                double d0 = dh[0][j], d1 = dh[1][j], d2 = dh[2][j];
                if (d0 == 0 && d1 == 0 && d2 == 0) continue;
                for (int p = colIdx[j]; p < colIdx[j + 1]; p++) {
                    int r = 3 * rows[p];
                    double val = vals[p];
                    x[r] += val * d0;
                    x[r + 1] += val * d1;
                    x[r + 2] += val * d2;
                }
            }
            substitute(x);
            for (int i = 0; i < nf; i++) {
                int v = freeVertices[i];
                for (int k = 0; k < 3; k++) dest[3 * v + k] = rest[3 * v + k] + x[3 * i + k];
            }
        }
        for (int v : fixedVertices) System.arraycopy(rest, 3 * v, dest, 3 * v, 3);
        for (int i = 0; i < nh; i++) System.arraycopy(handleTargets, 3 * i, dest, 3 * handles[i], 3);
    }
}
