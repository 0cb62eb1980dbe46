package org.facefit.mapping;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.Supplier;
import org.facefit.correspond.SurfacePoint;
import org.facefit.mesh.Mesh;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.facefit.linalg.SparseSolver;
import org.facefit.param.BarycentricMapper;
import org.facefit.param.MeshRegion;
import org.facefit.param.OneRingWeights;
import org.facefit.param.Parameterizer;
import org.facefit.param.WeightKind;

/**
 * Interior point constraints of the mapping: a
 * correspondence inside the face region but on no contour bounding it (a nose tip, a chin point)
 * pulls the UVs around it so that its mesh point lands on its texture point.
 *
 * <p>The contour map {@code UV₀ = M·T} (FaceFit paper §4.3, {@link BarycentricMapper}) is kept and a
 * correction field added that vanishes on every contour vertex:
 * {@code UV = UV₀ + K·(T_int − S·UV₀)}, where {@code S·UV₀} is UV₀ at the constraint points
 * (barycentric in their triangles) and the columns of K are smooth bumps that vanish on the
 * contours: with {@code L = I − Λ} the flattening's normalised convex-combination operator (the
 * project's weights, {@link OneRingWeights}) on the free face vertices, {@code L·w = e_c},
 * {@code L·u = w} — a discrete biharmonic function (Navier conditions u = 0, Lu = 0 on the
 * contours) with a point load on the constraint's own vertices (the corners of its triangle, or its
 * vertex, that lie on no contour and belong to no earlier constraint). The columns are then
 * multiplied by {@code (S·K)⁻¹}, so every constraint point lands exactly on its texture point even
 * when constraints share a triangle. (A harmonic column, value 1 pinned at the vertex, is
 * log-singular there: its one-ring followed by far less than the vertex and a 10 px pull folded it;
 * the biharmonic bump is C¹ at the load.) Still linear in the texture points, so moving one
 * is a rank-one update ({@link #contourControlMoved}, {@link #targetMoved}).
 *
 * <p>Calling order: {@link #select} → {@link #precompute} (one LU factorization, two
 * block back-substitutions for all constraints) → {@link #apply} after every full map; the incremental updates after it.
 */
final class InteriorConstraints {
    /** Barycentric coordinates below this do not make a corner a constrained vertex. */
    static final double MIN_CORNER_WEIGHT = 1e-9;

    /** A constraint point: its corners (all in the region) with weights, and the corners it owns. */
    record Point(int id, int[] corners, double[] weights, int[] own) {}

    private final List<Point> points;
    private final int[] rowVertex;     // region vertices, sorted
    private final double[][] k;        // per constraint, per region row: the column of K (S K = I)
    private final double[] delta;      // 2 per constraint: the offsets currently added to the UVs
    private boolean[] mark;

    private InteriorConstraints(List<Point> points, int[] rowVertex, double[][] k) {
        this.points = points;
        this.rowVertex = rowVertex;
        this.k = k;
        this.delta = new double[2 * points.size()];
    }

    /**
     * Chooses the candidates that can constrain the map: all corners inside {@code region}, at least
     * one corner (weight &gt; {@link #MIN_CORNER_WEIGHT}) on no contour and not owned by an earlier one.
     *
     * @param ids        correspondence ids of the candidates
     * @param meshPoints their mesh points
     * @param onContour  per mesh vertex, whether it is on a contour bounding the region
     * @return the accepted points, in candidate order (the others are not usable: outside the region or on a contour)
     */
    static List<Point> select(Mesh mesh, MeshRegion region, boolean[] onContour, int[] ids, List<SurfacePoint> meshPoints) {
        boolean[] owned = new boolean[mesh.vertexCount()];
        List<Point> out = new ArrayList<>();
        for (int c = 0; c < ids.length; c++) {
            SurfacePoint sp = meshPoints.get(c);
            int[] corners;
            double[] w;
            if (sp.isVertex()) {
                corners = new int[] {sp.vertex()};
                w = new double[] {1};
            } else {
                int t = sp.triangle();
                corners = new int[] {mesh.vertex(t, 0), mesh.vertex(t, 1), mesh.vertex(t, 2)};
                w = new double[] {sp.b0(), sp.b1(), sp.b2()};
            }
            boolean inside = true;
            for (int v : corners) inside &= region.contains(v);
            if (!inside) continue;
            int[] own = new int[corners.length];
            int n = 0;
            for (int i = 0; i < corners.length; i++) {
                int v = corners[i];
                if (w[i] > MIN_CORNER_WEIGHT && !onContour[v] && !owned[v]) own[n++] = v;
            }
            if (n == 0) continue;
            own = Arrays.copyOf(own, n);
            for (int v : own) owned[v] = true;
            out.add(new Point(ids[c], corners, w, own));
        }
        return out;
    }

    /**
     * Factors the system on the face region (contour vertices and the constraints' own vertices
     * constrained) and solves the columns of K.
     *
     * @param contourLoops the mesh contour loops bounding the region (outer border and holes)
     */
    static InteriorConstraints precompute(double[] positions, MeshRegion region, List<int[]> contourLoops, List<Point> points,
                                          WeightKind weights, Parameterizer.OrderingKind ordering) {
        return precompute(positions, region, contourLoops, points, weights, ordering, () -> null);
    }

    /**
     * As {@link #precompute(double[], MeshRegion, List, List, WeightKind, Parameterizer.OrderingKind)},
     * ordered by {@code vertexOrder} when it gives an order: region vertices in elimination order, a
     * superset of the free ones (the flattening's, {@link Parameterizer#orderingListener}; the region
     * minus its contours is a subgraph of the flattening's graph, so the induced order's fill is at
     * most the flattening factor's there). It is asked for after the system is assembled, so it may
     * wait for another thread; null: {@code ordering} orders the system.
     */
    static InteriorConstraints precompute(double[] positions, MeshRegion region, List<int[]> contourLoops, List<Point> points,
                                          WeightKind weights, Parameterizer.OrderingKind ordering, Supplier<int[]> vertexOrder) {
        int nv = region.meshVertexCount();
        boolean[] fixed = new boolean[nv];
        for (int[] l : contourLoops) for (int v : l) fixed[v] = true;
        int[] rows = region.vertices();
        int[] unknownOf = new int[nv];
        Arrays.fill(unknownOf, -1);
        int nu = 0;
        int[] unknown = new int[rows.length];
        for (int v : rows) if (!fixed[v]) { unknownOf[v] = nu; unknown[nu++] = v; }
        unknown = Arrays.copyOf(unknown, nu);
        // L = I − Λ on the free vertices (normalised convex weights, contour neighbours are 0)
        OneRingWeights w = weights.create(positions, region.triangles(), nv, unknown);
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(nu, nu, nu * 8);
        for (int r = 0; r < nu; r++) {
            t.addItem(r, r, 1);
            for (int q = w.rowStart(r); q < w.rowStart(r + 1); q++) {
                int c = unknownOf[w.neighbor(q)];
                if (c >= 0) t.addItem(r, c, -w.lambda(r, q));
            }
        }
        DMatrixSparseCSC l = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        SparseSolver solver = new SparseSolver();
        int[] perm = induced(vertexOrder.get(), unknownOf, nu);
        if (perm == null) solver.precompute(l, ordering.create(), SparseSolver.Kind.GENERAL);
        else solver.precompute(l, perm, SparseSolver.Kind.GENERAL);
        int n = points.size();
        double[][] k = new double[n][];
        double[][] src = new double[n][nu], mid = new double[n][nu], sol = new double[n][nu];
        for (int c = 0; c < n; c++) for (int v : points.get(c).own()) src[c][unknownOf[v]] = 1;
        // biharmonic bump: L u = w, L w = point load (u = 0 and Lu = 0 on the contours)
        solver.solveBlock(src, mid);
        solver.solveBlock(mid, sol);
        for (int c = 0; c < n; c++) {
            double[] col = new double[rows.length];
            for (int r = 0; r < rows.length; r++) {
                int u = unknownOf[rows[r]];
                col[r] = u < 0 ? 0 : sol[c][u];
            }
            k[c] = col;
        }
        // A = S·K (the columns evaluated at the constraint points); K ← K·A⁻¹ so that S·K = I
        double[][] a = new double[n][n];
        for (int i = 0; i < n; i++) for (int m = 0; m < n; m++) a[i][m] = at(points.get(i), k[m], rows);
        double[][] inv = invert(a);
        double[][] kk = new double[n][rows.length];
        for (int m = 0; m < n; m++) for (int j = 0; j < n; j++) {
            double f = inv[j][m];
            if (f == 0) continue;
            for (int r = 0; r < rows.length; r++) kk[m][r] += k[j][r] * f;
        }
        return new InteriorConstraints(List.copyOf(points), rows, kk);
    }

    /** The unknowns in the order their vertices take in {@code order}; null without an order or when it misses an unknown. */
    private static int[] induced(int[] order, int[] unknownOf, int nu) {
        if (order == null) return null;
        int[] perm = new int[nu];
        boolean[] seen = new boolean[nu];
        int n = 0;
        for (int v : order) {
            int u = v >= 0 && v < unknownOf.length ? unknownOf[v] : -1;
            if (u >= 0 && !seen[u]) { seen[u] = true; perm[n++] = u; }
        }
        return n == nu ? perm : null;
    }

    /** A column (values per region row) evaluated at a constraint point, barycentrically. */
    private static double at(Point p, double[] col, int[] rows) {
        double s = 0;
        for (int i = 0; i < p.corners().length; i++) s += p.weights()[i] * col[Arrays.binarySearch(rows, p.corners()[i])];
        return s;
    }

    /** Gauss–Jordan with partial pivoting; n is the number of constraints (small). */
    private static double[][] invert(double[][] a) {
        int n = a.length;
        double[][] m = new double[n][2 * n];
        for (int i = 0; i < n; i++) { System.arraycopy(a[i], 0, m[i], 0, n); m[i][n + i] = 1; }
        for (int c = 0; c < n; c++) {
            int p = c;
            for (int r = c + 1; r < n; r++) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
            if (Math.abs(m[p][c]) < 1e-12) {
                throw new IllegalArgumentException("interior constraints are not independent (constraint " + c + ")");
            }
            double[] t = m[c]; m[c] = m[p]; m[p] = t;
            double d = m[c][c];
            for (int j = 0; j < 2 * n; j++) m[c][j] /= d;
            for (int r = 0; r < n; r++) {
                if (r == c || m[r][c] == 0) continue;
                double f = m[r][c];
                for (int j = 0; j < 2 * n; j++) m[r][j] -= f * m[c][j];
            }
        }
        double[][] inv = new double[n][n];
        for (int i = 0; i < n; i++) System.arraycopy(m[i], n, inv[i], 0, n);
        return inv;
    }

    /** Number of constraints. */
    int size() { return points.size(); }

    /** The accepted points, in constraint order. */
    List<Point> points() { return points; }

    /** UV (#V by 2) at constraint point c, barycentrically. */
    private double uAt(int c, double[] uv, int d) {
        Point p = points.get(c);
        double s = 0;
        for (int i = 0; i < p.corners().length; i++) s += p.weights()[i] * uv[2 * p.corners()[i] + d];
        return s;
    }

    /**
     * After a full map ({@code uv} holds UV₀ on the region): adds the correction. The constraints'
     * texture points (UV units) are {@code controls[2·(offset + c) …]}.
     */
    void apply(double[] controls, int offset, double[] uv) {
        for (int c = 0; c < points.size(); c++) {
            delta[2 * c] = controls[2 * (offset + c)] - uAt(c, uv, 0);
            delta[2 * c + 1] = controls[2 * (offset + c) + 1] - uAt(c, uv, 1);
        }
        add(delta, uv, 1);
    }

    private void add(double[] d, double[] uv, double sign) {
        for (int c = 0; c < points.size(); c++) {
            double du = sign * d[2 * c], dv = sign * d[2 * c + 1];
            if (du == 0 && dv == 0) continue;
            double[] col = k[c];
            for (int r = 0; r < rowVertex.length; r++) {
                double f = col[r];
                if (f == 0) continue;
                int v = rowVertex[r];
                uv[2 * v] += f * du;
                uv[2 * v + 1] += f * dv;
            }
        }
    }

    /**
     * After {@code mapper.moveControl(j, …)} moved contour control j by (du, dv): the rank-one
     * change of the correction, {@code −K·S·M[:,j]·Δ}.
     */
    void contourControlMoved(BarycentricMapper mapper, int j, double du, double dv, double[] uv) {
        double[] d = new double[delta.length];
        for (int c = 0; c < points.size(); c++) {
            Point p = points.get(c);
            double s = 0;
            for (int i = 0; i < p.corners().length; i++) s += p.weights()[i] * mapper.coefficient(p.corners()[i], j);
            d[2 * c] = -s * du;
            d[2 * c + 1] = -s * dv;
            delta[2 * c] += d[2 * c];
            delta[2 * c + 1] += d[2 * c + 1];
        }
        add(d, uv, 1);
    }

    /** Constraint c's texture point moved by (du, dv) (UV units): {@code K[:,c]·Δ}. */
    void targetMoved(int c, double du, double dv, double[] uv) {
        double[] d = new double[delta.length];
        d[2 * c] = du;
        d[2 * c + 1] = dv;
        delta[2 * c] += du;
        delta[2 * c + 1] += dv;
        add(d, uv, 1);
    }

    /**
     * After some region rows were mapped again by UV₀ alone ({@link BarycentricMapper#mapRows}, a
     * drag step): takes the old correction off the other rows and applies the new one everywhere.
     */
    void rowsRemapped(int[] rows, double[] controls, int offset, double[] uv) {
        int nv = uv.length / 2;
        if (mark == null || mark.length != nv) mark = new boolean[nv];
        for (int v : rows) mark[v] = true;
        for (int c = 0; c < points.size(); c++) {
            double du = delta[2 * c], dv = delta[2 * c + 1];
            double[] col = k[c];
            for (int r = 0; r < rowVertex.length; r++) {
                int v = rowVertex[r];
                if (mark[v]) continue;
                uv[2 * v] -= col[r] * du;
                uv[2 * v + 1] -= col[r] * dv;
            }
        }
        for (int v : rows) mark[v] = false;
        apply(controls, offset, uv);
    }
}
