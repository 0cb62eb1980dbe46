package org.facefit.param;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.TwoColumns;

/**
 * Windowed re-flatten for interactive drags (FaceFit paper §4.4: template drag → deformation →
 * re-parameterization of §4.3 → remap): only the unknowns of a window W around the moved vertices
 * are solved again, the rest of the flattening of the {@link Parameterizer} is kept.
 *
 * <p>Why a window suffices: row i of the mean value system {@code u_i = Σ_j λ_ij u_j} (Floater 2003,
 * Eq. 5 weights) depends only on the positions of i's one-ring, so a deformation of the vertex set
 * D changes only the rows of D's one-ring R (plus the rows of a hole's loop when its virtual centre
 * moves). The exact new flattening changes everywhere, but the change decays with the distance
 * from R (the system is a discrete harmonic-like problem). W is R grown by {@code margin} rings of
 * the weight graph; on W the system
 * {@code A_WW x_W = B_W c + (Σ_{j ∉ W} w_ij x_j)} is solved with the unknowns outside W (the
 * window's outer ring) <em>held fixed</em> at their current values (a Dirichlet condition) — the
 * approximation. Its error against the exact global re-flatten is measured in
 * docs/benchmarks/reflatten.md and tested by {@code LocalReflattenerTest}; with unchanged positions
 * it reproduces the current solution.
 *
 * <p>Calling order: 1. {@link Parameterizer#precompute} and {@link Parameterizer#solve} (a current
 * solution is needed), 2. at drag start {@link #precompute(int[], int)} with the vertices the drag
 * may move (builds and factors the window system once; its pattern is fixed for the drag),
 * 3. each drag step {@link #solve(double[], double[], double[])}: copies the moved positions,
 * recomputes the affected mean value rows (also in the parameterizer, which becomes dirty), solves
 * the window and writes its UVs, 4. at drag end {@link Parameterizer#commit()} then
 * {@link Parameterizer#solve} for the exact global flattening (the refactor may run in the
 * background; until then the windowed result is shown).
 *
 * <p>Solving the window: {@link Mode#ITERATE} (default) runs BiCGSTAB ({@link DualBiCgStab})
 * preconditioned by the drag-start factorization, started from a projection onto the last steps'
 * solutions ({@link SolutionHistory}); {@link Mode#REFACTOR} refactors the
 * window matrix (same pattern, same ordering) each step. Which is faster: docs/benchmarks/reflatten.md.
 */
public final class LocalReflattener {
    /** How each step solves the window system. */
    public enum Mode { ITERATE, REFACTOR }

    /** One step: window size, iterations (0 for a refactor), final relative residual. */
    public record StepStats(int windowUnknowns, int iterations, boolean refactored, double relativeResidual) {}

    /**
     * Rings grown around the changed rows by default, at the embedded head's resolution. Measured
     * (docs/benchmarks/reflatten.md, a strong mouth drag moving the flattening by 6 px at 512²):
     * max flat-UV error against the global re-flatten 0.07 px at 512² (0.56 px at 4096²) on the
     * head, 0.07 / 0.09 px with {@code 8 << k} rings after k = 1 / 2 midpoint subdivisions; the
     * window is then about half the face. The error is set by the physical width of the margin,
     * so on a subdivided mesh (k midpoint levels) use {@code DEFAULT_MARGIN << k}.
     */
    public static final int DEFAULT_MARGIN = 8;

    private final Parameterizer par;
    private Mode mode = Mode.ITERATE;
    private double tolerance = 1e-10;
    private int maxIterations = 20;

    private OneRingWeights weights;
    private int[] moved;
    private boolean[] isMoved;
    private int[] affectedVertices;
    private int[] affectedRows;
    private int[] windowRows;
    private int[] localOf;
    private int[] entryL;
    private int[] diagL;
    private DMatrixSparseCSC local;
    private final DualLu solver = new DualLu();
    private final DualBiCgStab bicg = new DualBiCgStab();
    private final SolutionHistory history = new SolutionHistory();
    private double[] xu, xv, bu, bv, ru, rv;
    private int[] windowMeshVertices;
    private int[] ringVertices;
    private StepStats last;

    /** A window re-flattener of {@code parameterizer} (which must be precomputed before {@link #precompute}). */
    public LocalReflattener(Parameterizer parameterizer) {
        this.par = parameterizer;
    }

    public LocalReflattener mode(Mode m) { this.mode = m; return this; }

    /** Relative residual of the window system at which {@link Mode#ITERATE} stops (default 1e-10). */
    public LocalReflattener tolerance(double tol) {
        if (!(tol > 0)) throw new IllegalArgumentException("tolerance must be positive: " + tol);
        this.tolerance = tol;
        return this;
    }

    /** Iterations before {@link Mode#ITERATE} gives up and refactors the window (default 20). */
    public LocalReflattener maxIterations(int n) {
        if (n < 1) throw new IllegalArgumentException("maxIterations must be positive: " + n);
        this.maxIterations = n;
        return this;
    }

    public Mode mode() { return mode; }

    /**
     * Builds and factors the window system for a drag that moves (at most) {@code movedVertices}.
     *
     * @param movedVertices mesh vertex ids the drag may move (others of the region must stay put:
     *                      {@link #solve} checks); ids outside the region are ignored. Constrained
     *                      vertices may be listed only if their constrained UV stays put or they
     *                      are next to the window (their new UV is read from {@code constrainedUV})
     * @param margin        rings of the weight graph added around the changed rows (≥ 0); the
     *                      error depends on the margin's physical width: {@link #DEFAULT_MARGIN}
     *                      at the embedded head's resolution, {@code DEFAULT_MARGIN << k} after k
     *                      midpoint subdivisions
     * @throws IllegalStateException    if the parameterizer has no solution yet
     * @throws IllegalArgumentException if a moved id is not a mesh vertex or margin is negative
     */
    public void precompute(int[] movedVertices, int margin) {
        if (!par.hasSolution()) throw new IllegalStateException("the parameterizer needs a solution: precompute and solve it first");
        if (margin < 0) throw new IllegalArgumentException("margin must be >= 0, got " + margin);
        weights = par.weightsView();
        int nv = par.meshVertexCount();
        int[] unknownIndex = par.unknownIndexView();
        int[] unknownVertex = par.unknownVertexView();
        int aug = unknownIndex.length;
        int[] vtStart = par.triangleStartView(), vt = par.vertexTrianglesView(), tris = par.augTrianglesView();
        int[] region = par.regionVerticesView();
        boolean[] inRegion = new boolean[nv];
        for (int v : region) inRegion[v] = true;
        isMoved = new boolean[nv];
        int nm = 0;
        int[] mv = new int[movedVertices.length];
        for (int v : movedVertices) {
            if (v < 0 || v >= nv) throw new IllegalArgumentException("moved vertex " + v
                    + " is not a vertex of the mesh (0.." + (nv - 1) + ")");
            // a vertex outside the region does not enter the flattening
            if (inRegion[v] && !isMoved[v]) { isMoved[v] = true; mv[nm++] = v; }
        }
        moved = Arrays.copyOf(mv, nm);
        // rows whose weights change: the one-ring (through triangles) of every moved vertex; a moved
        // vertex on a filled loop moves the loop's virtual centre, which changes the rows of its ring too
        boolean[] affected = new boolean[aug];
        int[] list = new int[aug];
        int na = 0;
        boolean[] centreMoved = new boolean[aug];
        for (int v : moved) {
            for (int i = vtStart[v]; i < vtStart[v + 1]; i++) {
                for (int c = 0; c < 3; c++) {
                    int u = tris[3 * vt[i] + c];
                    if (!affected[u]) { affected[u] = true; list[na++] = u; }
                    if (u >= nv) centreMoved[u] = true;
                }
            }
        }
        for (int c = nv; c < aug; c++) {
            if (!centreMoved[c]) continue;
            for (int i = vtStart[c]; i < vtStart[c + 1]; i++) {
                for (int k = 0; k < 3; k++) {
                    int u = tris[3 * vt[i] + k];
                    if (!affected[u]) { affected[u] = true; list[na++] = u; }
                }
            }
        }
        affectedVertices = Arrays.copyOf(list, na);
        int[] rows = new int[na];
        int nr = 0;
        for (int u : affectedVertices) if (unknownIndex[u] >= 0) rows[nr++] = unknownIndex[u];
        affectedRows = Arrays.copyOf(rows, nr);
        // window: the changed rows grown by margin rings over the unknowns of the weight graph
        int nu = unknownVertex.length;
        localOf = new int[nu];
        Arrays.fill(localOf, -1);
        int[] w = new int[nu];
        int nw = 0;
        for (int r : affectedRows) { localOf[r] = 0; w[nw++] = r; }
        int ringStart = 0;
        for (int ring = 0; ring < margin; ring++) {
            int ringEnd = nw;
            for (int k = ringStart; k < ringEnd; k++) {
                int r = w[k];
                for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                    int j = unknownIndex[weights.neighbor(q)];
                    if (j >= 0 && localOf[j] < 0) { localOf[j] = 0; w[nw++] = j; }
                }
            }
            ringStart = ringEnd;
        }
        windowRows = Arrays.copyOf(w, nw);
        Arrays.sort(windowRows);
        for (int i = 0; i < nw; i++) localOf[windowRows[i]] = i;
        buildLocalPattern();
        assembleLocal();
        int[] perm = new MinimumDegree().order(local);
        solver.precompute(local, perm);
        xu = new double[nw]; xv = new double[nw]; bu = new double[nw]; bv = new double[nw];
        ru = new double[nw]; rv = new double[nw];
        history.clear();
        // the mesh vertices written by solve, and the fixed outer ring (for callers and tests)
        int nwm = 0;
        int[] wm = new int[nw];
        for (int r : windowRows) if (unknownVertex[r] < nv) wm[nwm++] = unknownVertex[r];
        windowMeshVertices = Arrays.copyOf(wm, nwm);
        Arrays.sort(windowMeshVertices);
        boolean[] inRing = new boolean[aug];
        int nring = 0;
        int[] ring = new int[aug];
        for (int r : windowRows) {
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                int j = weights.neighbor(q);
                int u = unknownIndex[j];
                if (u >= 0 && localOf[u] < 0 && !inRing[j] && j < nv) { inRing[j] = true; ring[nring++] = j; }
            }
        }
        ringVertices = Arrays.copyOf(ring, nring);
        Arrays.sort(ringVertices);
        last = null;
    }

    private void buildLocalPattern() {
        int nw = windowRows.length;
        int[] unknownIndex = par.unknownIndexView();
        int total = 0;
        for (int r : windowRows) total += weights.rowStart(r + 1) - weights.rowStart(r);
        entryL = new int[total];
        diagL = new int[nw];
        int[] count = new int[nw + 1];
        for (int i = 0; i < nw; i++) {
            int r = windowRows[i];
            count[i + 1]++;
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                int u = unknownIndex[weights.neighbor(q)];
                if (u >= 0 && localOf[u] >= 0) count[localOf[u] + 1]++;
            }
        }
        for (int c = 0; c < nw; c++) count[c + 1] += count[c];
        local = new DMatrixSparseCSC(nw, nw, count[nw]);
        local.nz_length = count[nw];
        System.arraycopy(count, 0, local.col_idx, 0, nw + 1);
        int[] fill = Arrays.copyOf(count, nw);
        int e = 0;
        for (int i = 0; i < nw; i++) {
            int r = windowRows[i];
            // rows pushed in increasing i: each column's rows end up sorted
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++, e++) {
                int u = unknownIndex[weights.neighbor(q)];
                entryL[e] = -1;
                if (u >= 0 && localOf[u] >= 0) {
                    int p = fill[localOf[u]]++;
                    local.nz_rows[p] = i;
                    entryL[e] = p;
                }
            }
            int p = fill[i]++;
            local.nz_rows[p] = i;
            diagL[i] = p;
        }
        local.indicesSorted = true;
    }

    private void assembleLocal() {
        int e = 0;
        for (int i = 0; i < windowRows.length; i++) {
            int r = windowRows[i];
            double sum = 0;
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++, e++) {
                double wq = weights.weight(q);
                sum += wq;
                if (entryL[e] >= 0) local.nz_values[entryL[e]] = -wq;
            }
            local.nz_values[diagL[i]] = sum;
        }
    }

    /** Right-hand side: constrained neighbours and the fixed unknowns outside the window. */
    private void assembleRhs(double[] constrainedUV) {
        int[] unknownIndex = par.unknownIndexView();
        int[] constrainedIndex = par.constrainedIndexView();
        double[] gu = par.solutionU(), gv = par.solutionV();
        int e = 0;
        for (int i = 0; i < windowRows.length; i++) {
            int r = windowRows[i];
            double su = 0, sv = 0;
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++, e++) {
                if (entryL[e] >= 0) continue;
                int j = weights.neighbor(q);
                double wq = weights.weight(q);
                int c = constrainedIndex[j];
                if (c >= 0) {
                    su += wq * constrainedUV[2 * c];
                    sv += wq * constrainedUV[2 * c + 1];
                } else {
                    int u = unknownIndex[j];
                    su += wq * gu[u];
                    sv += wq * gv[u];
                }
            }
            bu[i] = su;
            bv[i] = sv;
        }
    }

    /**
     * One drag step: takes the new positions of the moved vertices, recomputes the affected mean
     * value rows, solves the window with its outer ring fixed and writes the window's UVs.
     *
     * @param positions     #V by 3 mesh positions (only the moved set may differ from the last call)
     * @param constrainedUV #constrained by 2, as for {@link Parameterizer#solve}; constrained
     *                      vertices outside the window's rows are assumed unchanged
     * @param uv            #V by 2; written at {@link #windowVertices()} only
     */
    public void solve(double[] positions, double[] constrainedUV, double[] uv) {
        if (local == null) throw new IllegalStateException("precompute first");
        if (weights != par.weightsView()) throw new IllegalStateException(
                "the parameterizer was precomputed again: precompute the window again");
        if (constrainedUV.length != 2 * par.constrainedCount()) throw new IllegalArgumentException("expected " + 2 * par.constrainedCount()
                + " constrained coordinates, got " + constrainedUV.length);
        int nv = par.meshVertexCount();
        if (uv.length != 2 * nv) throw new IllegalArgumentException("expected " + 2 * nv + " uv coordinates, got " + uv.length);
        par.moveVertices(positions, moved, isMoved);
        weights.recompute(par.augPositionsView(), affectedVertices);
        par.assembleRows(affectedRows);
        assembleLocal();
        assembleRhs(constrainedUV);
        double[] gu = par.solutionU(), gv = par.solutionV();
        int nw = windowRows.length;
        for (int i = 0; i < nw; i++) { xu[i] = gu[windowRows[i]]; xv[i] = gv[windowRows[i]]; }
        boolean residualCurrent = mode == Mode.ITERATE && history.initialGuess(local, bu, bv, xu, xv, ru, rv);
        if (mode == Mode.REFACTOR) {
            solver.refactor(local);
            solver.solve(bu, bv, xu, xv);
            last = new StepStats(nw, 0, true, residual());
        } else {
            iterate(residualCurrent);
        }
        history.remember(xu, xv);
        int[] unknownVertex = par.unknownVertexView();
        for (int i = 0; i < nw; i++) {
            int r = windowRows[i];
            gu[r] = xu[i];
            gv[r] = xv[i];
            int v = unknownVertex[r];
            if (v < nv) { uv[2 * v] = xu[i]; uv[2 * v + 1] = xv[i]; }
        }
    }

    /**
     * {@link DualBiCgStab} preconditioned by the drag-start factorization; refactors the window when
     * it does not reach the tolerance in {@code maxIterations}.
     */
    private void iterate(boolean residualCurrent) {
        double res = residualCurrent ? TwoColumns.relativeResidual(bu, bv, ru, rv, xu.length) : residual();
        int it = 0;
        if (res > tolerance) {
            it = bicg.iterate(local, solver, bu, bv, xu, xv, ru, rv, tolerance, maxIterations);
            res = residual(); // the true residual, not the recurrence's
        }
        if (res > tolerance) {
            solver.refactor(local);
            solver.solve(bu, bv, xu, xv);
            last = new StepStats(xu.length, it, true, residual());
        } else {
            last = new StepStats(xu.length, it, false, res);
        }
    }

    /** r = b − A_WW x on the window; the relative residual. */
    private double residual() {
        return TwoColumns.residual(local, bu, bv, xu, xv, ru, rv);
    }

    /** Mesh vertices whose UVs {@link #solve} writes (the window's free vertices), sorted (a copy). */
    public int[] windowVertices() { return windowMeshVertices.clone(); }
    /** Free mesh vertices just outside the window, held fixed (the Dirichlet ring), sorted (a copy). */
    public int[] fixedRing() { return ringVertices.clone(); }
    /** The moved vertices given to {@link #precompute}, without duplicates (a copy). */
    public int[] movedVertices() { return moved.clone(); }
    /** Unknowns of the window system. */
    public int windowUnknowns() { return windowRows.length; }
    /** Nonzeros of the window's LU factors. */
    public long factorNonZeros() { return solver.factorNonZeros(); }
    /** How the last {@link #solve} went, or null before the first. */
    public StepStats lastStep() { return last; }
}
