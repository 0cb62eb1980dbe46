package org.facefit.craft;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.ejml.sparse.csc.CommonOps_DSCC;
import org.facefit.deform.RegionOfInterest;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.SparseSolver;
import org.facefit.mesh.MeshTopology;

/**
 * The least-squares system of the paper's Eq. 2 over a region of interest:
 * <pre>   argmin_v Σ_i ‖L(v_i) − β_i‖² + Σ_{c} W_c ‖v_c − t_c‖²</pre>
 * with L the uniform (umbrella) Laplacian L(v_i) = v_i − (1/deg i) Σ_j v_j as in FiberMesh, one row
 * per ROI vertex (its fixed ring included, so the surface joins the still part smoothly), unknowns
 * the ROI's interior vertices (the fixed ring and everything outside stay where they are), and one
 * diagonal term per constrained vertex c: the SOI constraints C1 and the FAE terms of Eq. 1 both
 * have this form (several terms on one vertex add their weights and their weighted targets), so
 * the caller gives per constrained vertex the summed weight W_c here and the summed W·t at each solve.
 *
 * <p>The normal equations (AᵀA + diag W) x = Aᵀ(β − k) + Σ W t, k the known vertices' part of the
 * rows, have a matrix that depends only on the face at the start of the drag, the ROI and the
 * weights: {@link #precompute} orders the unknowns (minimum degree, org.facefit.linalg, EJML with
 * FillReducing.NONE) and factors it once per drag; {@link #solve} is one right-hand side product
 * and the triangular solves for x, y, z. Calling order: 1. {@link #precompute}, 2. {@link #solve}
 * per drag step. Not thread-safe.
 */
public final class LaplacianSystem {
    private int[] unknowns;        // ROI interior vertex ids, ascending
    private int[] unknownIndex;    // vertex → unknown, −1
    private int[] rows;            // ROI vertex ids (one Laplacian row each)
    private int[] rowStart, rowCol; // unknown columns of each row
    private double[] rowVal;
    private double[] known;        // per row, x y z: the known vertices' part of L(v)
    private int[] constrained;     // unknown index of each constrained vertex (−1: not an unknown, ignored)
    private final SparseSolver solver = new SparseSolver();
    private double[][] rhs, sol;

    /**
     * Builds and factors the normal equations for the face {@code positions}.
     *
     * @param constrainedVertices vertices with a diagonal term; those not in the ROI's interior are ignored
     * @param weights             the summed weight W_c of each, > 0
     */
    public void precompute(double[] positions, MeshTopology topo, RegionOfInterest roi, int[] constrainedVertices, double[] weights) {
        int n = topo.vertexCount();
        unknowns = roi.interior();
        unknownIndex = new int[n];
        Arrays.fill(unknownIndex, -1);
        for (int i = 0; i < unknowns.length; i++) unknownIndex[unknowns[i]] = i;
        rows = roi.vertices();
        int nu = unknowns.length;
        if (nu == 0) throw new IllegalArgumentException("the region of interest has no interior vertex (radius too small?)");
        rowStart = new int[rows.length + 1];
        int total = 0;
        for (int r = 0; r < rows.length; r++) total += topo.degree(rows[r]) + 1;
        rowCol = new int[total];
        rowVal = new double[total];
        known = new double[3 * rows.length];
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(rows.length, nu, total);
        int k = 0;
        for (int r = 0; r < rows.length; r++) {
            int v = rows[r];
            int deg = topo.degree(v);
            k = entry(t, r, v, 1.0, positions, k);
            for (int j = 0; j < deg; j++) k = entry(t, r, topo.neighbor(v, j), -1.0 / deg, positions, k);
            rowStart[r + 1] = k;
        }
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        DMatrixSparseCSC at = CommonOps_DSCC.transpose(a, null, null);
        DMatrixSparseCSC ata = CommonOps_DSCC.mult(at, a, null);
        constrained = new int[constrainedVertices.length];
        DMatrixSparseTriplet d = new DMatrixSparseTriplet(nu, nu, constrainedVertices.length);
        for (int c = 0; c < constrainedVertices.length; c++) {
            if (!(weights[c] > 0)) throw new IllegalArgumentException("constraint weight " + weights[c] + " is not positive");
            constrained[c] = unknownIndex[constrainedVertices[c]];
            if (constrained[c] >= 0) d.addItem(constrained[c], constrained[c], weights[c]);
        }
        DMatrixSparseCSC normal = CommonOps_DSCC.add(1, ata, 1, DConvertMatrixStruct.convert(d, (DMatrixSparseCSC) null), null, null, null);
        solver.precompute(normal, new MinimumDegree(), SparseSolver.Kind.SPD);
        rhs = new double[3][nu];
        sol = new double[3][nu];
    }

    private int entry(DMatrixSparseTriplet t, int r, int v, double w, double[] p, int k) {
        int u = unknownIndex[v];
        if (u >= 0) {
            t.addItem(r, u, w);
            rowCol[k] = u;
            rowVal[k++] = w;
        } else {
            for (int c = 0; c < 3; c++) known[3 * r + c] += w * p[3 * v + c];
        }
        return k;
    }

    /** The ROI vertices, one Laplacian row each, in row order (a copy). */
    public int[] rows() { return rows.clone(); }

    /** The unknown (free) vertices (a copy). */
    public int[] unknowns() { return unknowns.clone(); }

    /** Whether constrained vertex c (in the order given to {@link #precompute}) is an unknown (else it is ignored). */
    public boolean isFree(int c) { return constrained[c] >= 0; }

    /**
     * Solves one step.
     *
     * @param beta       per row, x y z: the target differential coordinates β_i
     * @param weightedTargets per constrained vertex, x y z: Σ W·t of its terms
     * @param out        #V by 3 positions: the unknowns are overwritten, every other vertex is left as it is
     */
    public void solve(double[] beta, double[] weightedTargets, double[] out) {
        int nu = unknowns.length;
        for (double[] b : rhs) Arrays.fill(b, 0);
        for (int r = 0; r < rows.length; r++) {
            double yx = beta[3 * r] - known[3 * r], yy = beta[3 * r + 1] - known[3 * r + 1], yz = beta[3 * r + 2] - known[3 * r + 2];
            for (int q = rowStart[r]; q < rowStart[r + 1]; q++) {
                int c = rowCol[q];
                double w = rowVal[q];
                rhs[0][c] += w * yx;
                rhs[1][c] += w * yy;
                rhs[2][c] += w * yz;
            }
        }
        for (int c = 0; c < constrained.length; c++) {
            int u = constrained[c];
            if (u < 0) continue;
            for (int d = 0; d < 3; d++) rhs[d][u] += weightedTargets[3 * c + d];
        }
        solver.solve(rhs, sol);
        for (int i = 0; i < nu; i++) for (int d = 0; d < 3; d++) out[3 * unknowns[i] + d] = sol[d][i];
    }

    /** Nonzeros of the Cholesky factor (for benchmarks). */
    public long factorNonZeros() { return solver.factorNonZeros(); }
}
