package org.facefit.param;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;
import org.facefit.linalg.MinimumDegree;
import org.facefit.linalg.MultigridSolver;
import org.facefit.linalg.NestedDissection;
import org.facefit.linalg.Ordering;
import org.facefit.linalg.ReverseCuthillMcKee;

/**
 * Floater's convex-combination parameterization (Floater 1997) of a {@link MeshRegion}: the
 * constrained vertices (the outer boundary on a convex curve, inner contours, feature points) are
 * given 2D positions, every other vertex i of the region satisfies {@code u_i = Σ_j λ_ij u_j} with
 * the weights λ chosen by {@link #weights(WeightKind)} — mean value ({@link MeanValueWeights},
 * Floater 2003; the default), shape-preserving ({@link ShapePreservingWeights}, Floater 1997) or
 * uniform ({@link UniformWeights}, Tutte) — the flattening step of the FaceFit paper §4.3.
 *
 * <p>Calling order: 1. {@link #precompute} (weights, fill-reducing ordering, LU factorization),
 * 2. {@link #solve} for any constrained positions (two back-substitutions), 3. during an
 * interactive deformation {@link #updateGeometry} then {@link #solve} (iterative, preconditioned
 * by the old factorization, warm-started), 4. {@link #commit} when the drag ends (refactors).
 *
 * <p>Holes: a boundary loop of the region that is not entirely constrained (an eye or mouth
 * opening whose points are free) is closed by a virtual fan vertex at the loop's centroid, so its
 * vertices get mean-value rows like interior ones. A constrained loop needs no closing. Each
 * connected part of the region needs at least one constrained vertex.
 *
 * <p>The system is {@code A x = B c} with A (#unknowns square) holding {@code Σ_k w_ik} on the
 * diagonal and {@code −w_ij} off it; not symmetric, so factored by LU (or solved by multigrid,
 * {@link SolverKind}); the solve strategy is {@link FlatteningSolve}.
 */
public final class Parameterizer {
    /** Which fill-reducing ordering {@link #precompute} uses. */
    public enum OrderingKind {
        NATURAL, REVERSE_CUTHILL_MCKEE, MINIMUM_DEGREE, NESTED_DISSECTION;

        /** A new ordering of this kind. */
        public Ordering create() {
            switch (this) {
                case NATURAL: return Ordering.NATURAL;
                case REVERSE_CUTHILL_MCKEE: return new ReverseCuthillMcKee();
                case MINIMUM_DEGREE: return new MinimumDegree();
                default: return new NestedDissection();
            }
        }
    }

    /** How the last {@link #solve} was done. */
    public record SolveStats(boolean direct, int iterations, double relativeResidual) {}

    /** Wall time of the stages of the last {@link #precompute}, in milliseconds (weights include assembling A). */
    public record PrecomputeTimes(double weightsMs, double orderingMs, double factorMs) {}

    private double tolerance = 1e-10;
    private int maxIterations = 30;

    private int meshVertices, augVertices;
    private double[] augPos;
    private int[] augTris;
    private List<int[]> filledLoops;
    private int[] regionVertices;
    private int[] constrained;
    private int[] constrainedIndex, unknownIndex, unknownVertex;
    private OneRingWeights weights;
    private WeightKind weightKind = WeightKind.MEAN_VALUE;
    private FlatteningMatrix matrix;
    private final FlatteningSolve strategy;
    private SolverKind solverKind = SolverKind.DIRECT;
    private double multigridTolerance = MultigridSolver.DEFAULT_TOLERANCE;
    private double[] bu, bv;
    private int[] vtStart, vt;
    private PrecomputeTimes lastTimes = new PrecomputeTimes(0, 0, 0);
    private Consumer<int[]> orderingListener;

    /**
     * With nested dissection: about the fill of minimum degree on the head, ordered many times
     * faster, and large separator fronts for the supernodal LU (docs/benchmarks/flatten.md).
     */
    public Parameterizer() {
        this(OrderingKind.NESTED_DISSECTION);
    }

    public Parameterizer(OrderingKind orderingKind) {
        this.strategy = new FlatteningSolve(orderingKind);
    }

    /** Relative residual ‖b − A x‖/‖b‖ the iterative re-solve after {@link #updateGeometry} stops at (default 1e-10). */
    public Parameterizer tolerance(double tol) {
        if (!(tol > 0)) throw new IllegalArgumentException("tolerance must be positive: " + tol);
        this.tolerance = tol;
        return this;
    }

    /** Iterations of the re-solve before it gives up and refactors (default 30). */
    public Parameterizer maxIterations(int n) {
        if (n < 1) throw new IllegalArgumentException("maxIterations must be positive: " + n);
        this.maxIterations = n;
        return this;
    }

    public double tolerance() { return tolerance; }

    /**
     * Called by {@link #precompute} as soon as the ordering is known, before the factorization, with
     * the free region vertices in elimination order (virtual hole vertices left out): another system
     * on a subgraph of the region's graph can take the induced order, whose fill is at most that of
     * this system's factor restricted to it; called with null when the multigrid solver
     * orders nothing. Null: none.
     */
    public Parameterizer orderingListener(Consumer<int[]> listener) {
        this.orderingListener = listener;
        return this;
    }

    /**
     * The weights of the linear system (default {@link WeightKind#MEAN_VALUE}, Floater 2003;
     * {@link WeightKind#SHAPE_PRESERVING} is Floater 1997, the FaceFit paper's §4.3); takes effect
     * at the next {@link #precompute}.
     */
    public Parameterizer weights(WeightKind kind) {
        this.weightKind = Objects.requireNonNull(kind, "kind");
        return this;
    }

    /**
     * How the system is solved (default {@link SolverKind#DIRECT}); with {@link SolverKind#MULTIGRID} every solve
     * iterates to the relative residual {@code tolerance} (default {@link MultigridSolver#DEFAULT_TOLERANCE}). Takes
     * effect at the next {@link #precompute}.
     */
    public Parameterizer solver(SolverKind kind, double tolerance) {
        if (!(tolerance > 0)) throw new IllegalArgumentException("tolerance must be positive: " + tolerance);
        this.solverKind = Objects.requireNonNull(kind, "kind");
        this.multigridTolerance = tolerance;
        return this;
    }

    /** The weight kind {@link #precompute} uses. */
    public WeightKind weightKind() { return weightKind; }

    /**
     * Builds and factors the system.
     *
     * @param positions   #V by 3 mesh positions
     * @param region      the triangles to flatten
     * @param constrained ids of region vertices whose 2D position {@link #solve} receives
     *                    (e.g. the outer loop, inner contours, feature points), no duplicates
     */
    public void precompute(double[] positions, MeshRegion region, int[] constrained) {
        meshVertices = region.meshVertexCount();
        if (positions.length != 3 * meshVertices) throw new IllegalArgumentException("expected " + 3 * meshVertices + " coordinates, got "
                + positions.length);
        this.constrained = constrained.clone();
        this.regionVertices = region.vertices();
        boolean[] isC = new boolean[meshVertices];
        for (int v : constrained) {
            if (v < 0 || v >= meshVertices || !region.contains(v)) throw new IllegalArgumentException("constrained vertex " + v
                    + " is not in the region");
            if (isC[v]) throw new IllegalArgumentException("constrained vertex " + v + " given twice");
            isC[v] = true;
        }
        if (constrained.length == 0) throw new IllegalArgumentException("at least one constrained vertex is needed");
        // close loops that are not fully constrained with a virtual fan vertex
        filledLoops = new ArrayList<>();
        for (int[] loop : region.boundaryLoops()) {
            boolean all = true;
            for (int v : loop) all &= isC[v];
            if (!all) filledLoops.add(loop);
        }
        augVertices = meshVertices + filledLoops.size();
        augPos = Arrays.copyOf(positions, 3 * augVertices);
        int[] rt = region.trianglesView();
        int fanTris = 0;
        for (int[] l : filledLoops) fanTris += l.length;
        augTris = Arrays.copyOf(rt, rt.length + 3 * fanTris);
        int w = rt.length;
        for (int h = 0; h < filledLoops.size(); h++) {
            int[] l = filledLoops.get(h);
            int c = meshVertices + h;
            for (int k = 0; k < l.length; k++) {
                // reversed against the loop so the fan continues the region's orientation
                augTris[w++] = l[(k + 1) % l.length];
                augTris[w++] = l[k];
                augTris[w++] = c;
            }
        }
        updateCentroids();
        constrainedIndex = new int[augVertices];
        unknownIndex = new int[augVertices];
        Arrays.fill(constrainedIndex, -1);
        Arrays.fill(unknownIndex, -1);
        for (int k = 0; k < constrained.length; k++) constrainedIndex[constrained[k]] = k;
        int nu = 0;
        int[] uv = new int[regionVertices.length + filledLoops.size()];
        for (int v : regionVertices) if (!isC[v]) { unknownIndex[v] = nu; uv[nu++] = v; }
        for (int h = 0; h < filledLoops.size(); h++) { unknownIndex[meshVertices + h] = nu; uv[nu++] = meshVertices + h; }
        unknownVertex = Arrays.copyOf(uv, nu);
        long t0 = System.nanoTime();
        weights = weightKind.create(augPos, augTris, augVertices, unknownVertex);
        matrix = new FlatteningMatrix(weights, nu, unknownIndex, constrainedIndex);
        matrix.assemble(weights);
        buildIncidence();
        long t1 = System.nanoTime();
        Consumer<int[]> onOrdering = orderingListener == null ? null
                : perm -> orderingListener.accept(perm == null ? null : eliminationOrder(perm));
        strategy.precompute(matrix.a, solverKind, multigridTolerance, onOrdering);
        lastTimes = new PrecomputeTimes((t1 - t0) / 1e6, strategy.orderingMs(), strategy.factorMs());
        bu = new double[nu]; bv = new double[nu];
    }

    /** The free region vertices (virtual hole vertices left out) in the elimination order of {@code perm}. */
    private int[] eliminationOrder(int[] perm) {
        int[] order = new int[perm.length];
        int n = 0;
        for (int u : perm) if (unknownVertex[u] < meshVertices) order[n++] = unknownVertex[u];
        return Arrays.copyOf(order, n);
    }

    private void updateCentroids() {
        for (int h = 0; h < filledLoops.size(); h++) {
            int[] l = filledLoops.get(h);
            double x = 0, y = 0, z = 0;
            for (int v : l) { x += augPos[3 * v]; y += augPos[3 * v + 1]; z += augPos[3 * v + 2]; }
            int c = meshVertices + h;
            augPos[3 * c] = x / l.length;
            augPos[3 * c + 1] = y / l.length;
            augPos[3 * c + 2] = z / l.length;
        }
    }

    private void buildIncidence() {
        int[] cnt = new int[augVertices + 1];
        for (int v : augTris) cnt[v + 1]++;
        for (int v = 0; v < augVertices; v++) cnt[v + 1] += cnt[v];
        vtStart = cnt;
        vt = new int[augTris.length];
        int[] fill = Arrays.copyOf(cnt, augVertices);
        for (int i = 0; i < augTris.length; i++) vt[fill[augTris[i]]++] = i / 3;
    }

    /**
     * Solves for the region's UVs.
     *
     * @param constrainedUV #constrained by 2 positions, in the order given to {@link #precompute}
     * @param uv            #V by 2 output; entries of vertices outside the region are left as they are
     */
    public void solve(double[] constrainedUV, double[] uv) {
        if (matrix == null) throw new IllegalStateException("precompute first");
        if (constrainedUV.length != 2 * constrained.length) throw new IllegalArgumentException("expected " + 2 * constrained.length
                + " constrained coordinates, got " + constrainedUV.length);
        if (uv.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices
                + " uv coordinates, got " + uv.length);
        int nu = matrix.diagPos.length;
        for (int r = 0; r < nu; r++) {
            double su = 0, sv = 0;
            for (int q = weights.rowStart(r); q < weights.rowStart(r + 1); q++) {
                int c = matrix.entryC[q];
                if (c >= 0) {
                    double wq = weights.weight(q);
                    su += wq * constrainedUV[2 * c];
                    sv += wq * constrainedUV[2 * c + 1];
                }
            }
            bu[r] = su;
            bv[r] = sv;
        }
        strategy.solve(bu, bv, tolerance, maxIterations);
        double[] xu = strategy.solutionU(), xv = strategy.solutionV();
        for (int r = 0; r < nu; r++) {
            int v = unknownVertex[r];
            if (v < meshVertices) { uv[2 * v] = xu[r]; uv[2 * v + 1] = xv[r]; }
        }
        for (int k = 0; k < constrained.length; k++) {
            uv[2 * constrained[k]] = constrainedUV[2 * k];
            uv[2 * constrained[k] + 1] = constrainedUV[2 * k + 1];
        }
    }

    /**
     * New 3D positions of the mesh (same connectivity): recomputes the mean value weights of the
     * rows touching moved vertices; the next {@link #solve} iterates with the old factorization as
     * preconditioner (until {@link #commit}).
     */
    public void updateGeometry(double[] positions) {
        if (matrix == null) throw new IllegalStateException("precompute first");
        if (positions.length != 3 * meshVertices) throw new IllegalArgumentException("expected " + 3 * meshVertices + " coordinates, got "
                + positions.length);
        boolean[] affected = new boolean[augVertices];
        int nAffected = 0;
        int[] list = new int[augVertices];
        boolean anyLoopMoved = false;
        for (int v : regionVertices) {
            boolean moved = false;
            for (int d = 0; d < 3; d++) moved |= augPos[3 * v + d] != positions[3 * v + d];
            if (!moved) continue;
            System.arraycopy(positions, 3 * v, augPos, 3 * v, 3);
            for (int i = vtStart[v]; i < vtStart[v + 1]; i++) {
                int t = vt[i];
                for (int c = 0; c < 3; c++) {
                    int u = augTris[3 * t + c];
                    if (!affected[u]) { affected[u] = true; list[nAffected++] = u; }
                    if (u >= meshVertices) anyLoopMoved = true;
                }
            }
        }
        if (nAffected == 0) return;
        if (anyLoopMoved) {
            updateCentroids();
            for (int h = 0; h < filledLoops.size(); h++) {
                int c = meshVertices + h;
                for (int i = vtStart[c]; i < vtStart[c + 1]; i++) {
                    for (int k = 0; k < 3; k++) {
                        int u = augTris[3 * vt[i] + k];
                        if (!affected[u]) { affected[u] = true; list[nAffected++] = u; }
                    }
                }
            }
        }
        weights.recompute(augPos, Arrays.copyOf(list, nAffected));
        matrix.assemble(weights);
        strategy.markStale();
    }

    /** Refactors the system for the current geometry (call when a drag ends); a no-op if nothing changed. */
    public void commit() {
        strategy.commit();
    }

    // ---- package-private hooks for LocalReflattener (windowed re-flatten during a drag) ----

    OneRingWeights weightsView() { return weights; }
    int[] unknownIndexView() { return unknownIndex; }
    int[] unknownVertexView() { return unknownVertex; }
    int[] constrainedIndexView() { return constrainedIndex; }
    int meshVertexCount() { return meshVertices; }
    int constrainedCount() { return constrained.length; }
    int[] triangleStartView() { return vtStart; }
    int[] vertexTrianglesView() { return vt; }
    int[] augTrianglesView() { return augTris; }
    double[] augPositionsView() { return augPos; }
    double[] solutionU() { return strategy.solutionU(); }
    double[] solutionV() { return strategy.solutionV(); }
    boolean hasSolution() { return strategy.hasSolution(); }
    int[] regionVerticesView() { return regionVertices; }

    /**
     * Copies the positions of {@code moved} (mesh ids) into the stored geometry and recomputes the
     * hole centroids; checks that no other region vertex moved.
     *
     * @throws IllegalArgumentException naming the first region vertex outside {@code moved} that moved
     */
    void moveVertices(double[] positions, int[] moved, boolean[] isMoved) {
        if (positions.length != 3 * meshVertices) throw new IllegalArgumentException("expected " + 3 * meshVertices + " coordinates, got "
                + positions.length);
        for (int v : regionVertices) {
            if (isMoved[v]) continue;
            if (augPos[3 * v] != positions[3 * v] || augPos[3 * v + 1] != positions[3 * v + 1]
                    || augPos[3 * v + 2] != positions[3 * v + 2]) {
                throw new IllegalArgumentException("vertex " + v
                        + " moved but is not in the window's moved set: precompute the window again");
            }
        }
        for (int v : moved) System.arraycopy(positions, 3 * v, augPos, 3 * v, 3);
        updateCentroids();
    }

    /** Re-assembles the rows of A of the given unknowns from the current weights; marks the factorization stale. */
    void assembleRows(int[] rows) {
        for (int r : rows) matrix.assembleRow(weights, r);
        strategy.markStale();
    }

    /** Stage times of the last {@link #precompute}. */
    public PrecomputeTimes lastPrecomputeTimes() { return lastTimes; }
    /** How the last solve went (direct or iterative, iterations, relative residual). */
    public SolveStats lastSolve() { return strategy.lastStats(); }
    /** Number of unknowns (free region vertices plus virtual hole vertices). */
    public int unknownCount() { return matrix.diagPos.length; }
    /** Nonzeros of the LU factors (0 with the multigrid solver). */
    public long factorNonZeros() { return strategy.factorNonZeros(); }
    /** The solver of the last precompute ({@link SolverKind#DIRECT} after a multigrid fallback). */
    public SolverKind solverInUse() { return strategy.solverInUse(); }
    /** The constrained vertex ids, in order (a copy). */
    public int[] constrained() { return constrained.clone(); }
    /** The loops closed by a virtual vertex (not fully constrained). */
    public List<int[]> filledLoops() { return List.copyOf(filledLoops); }
    /** Whether the geometry changed since the last factorization. */
    public boolean isDirty() { return strategy.isStale(); }
}
