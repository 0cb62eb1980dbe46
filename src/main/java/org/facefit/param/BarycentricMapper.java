package org.facefit.param;

import java.util.Arrays;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import java.util.stream.IntStream;

/**
 * The texture mapping of the FaceFit paper §4.3: each vertex of the flattened region gets its mean
 * value coordinates with respect to the flattened boundary polygon(s) (Floater 2003; for arbitrary
 * planar polygons and nested ones, holes included, Hormann and Floater 2006, "Mean value
 * coordinates for arbitrary planar polygons", ACM TOG 25, Eq. 7 with signed angles); the same
 * coordinates applied to the texture polygon give its texture coordinate.
 *
 * <p>Kept as a linear map {@code UV = M · T} from the texture control points T to the UVs of the
 * region's vertices (M: #region vertices by #controls, dense, column-major; with a
 * {@link ContourInterpolation} the controls are the feature points and M stays narrow). So moving
 * one texture point is a rank-one update of every UV ({@link #moveControl}): O(#vertices), no
 * factorization. Polygon vertices map exactly onto their texture points (rows of C).
 *
 * <p>Calling order: 1. flatten the region (e.g. {@link Parameterizer}), 2. {@link #precompute},
 * 3. {@link #map} with the texture control points, 4. {@link #moveControl} as points are dragged.
 */
public final class BarycentricMapper {
    private final int meshVertices;
    private final int[] vertices;
    private final int controls;
    private final double[] m;
    private double[] current;
    // kept for updateRows: the oriented polygon loops (vertex ids) concatenated into slots, each
    // slot with its flat position, its polygon row and its interpolation entry
    private final int[][] polyVertex;
    private final int[] loopStart;
    private final int[] slotRow;
    private final int[] slotA, slotB;
    private final double[] slotWB;
    private final int[] polygonRowOf;
    private final int[] rowOf;
    private final int totalPolygon;
    private ContourInterpolation interpolation;
    private final int[] slotVertex;    // mesh vertex of each slot
    // the row kernel over every slot (MeanValueKernel: loops laid out with wrap-around copies,
    // branch-free loops, one pair of sums per run of slots with the same control pair)
    private final MeanValueKernel full;
    // the drag step's split into a moving and a fixed part (null outside a windowed drag)
    private DragRows drag;
    private long lastExactRows, lastSplitRows;
    private final AtomicLong exactRows = new AtomicLong();
    private int dragBuilds;
    /** Rows per block of {@link #updateRows}. */
    private static final int ROW_BLOCK = 256;
    /** Below this many rows {@link #updateRows} stays on the calling thread. */
    private static final int PARALLEL_MIN_ROWS = 512;

    private BarycentricMapper(int meshVertices, int[] vertices, int controls, int[][] polyVertex, int[][] polyRow,
                              int[] polygonRowOf, int totalPolygon, ContourInterpolation interpolation, double[] flatUV) {
        this.meshVertices = meshVertices;
        this.vertices = vertices;
        this.controls = controls;
        this.m = new double[vertices.length * controls];
        this.polyVertex = polyVertex;
        this.polygonRowOf = polygonRowOf;
        this.totalPolygon = totalPolygon;
        loopStart = new int[polyVertex.length + 1];
        slotRow = new int[totalPolygon];
        for (int l = 0; l < polyVertex.length; l++) {
            loopStart[l + 1] = loopStart[l] + polyVertex[l].length;
            System.arraycopy(polyRow[l], 0, slotRow, loopStart[l], polyRow[l].length);
        }
        slotA = new int[totalPolygon]; slotB = new int[totalPolygon]; slotWB = new double[totalPolygon];
        slotVertex = new int[totalPolygon];
        for (int l = 0; l < polyVertex.length; l++) System.arraycopy(polyVertex[l], 0, slotVertex, loopStart[l], polyVertex[l].length);
        full = new MeanValueKernel(loopStart, null);
        this.rowOf = new int[meshVertices];
        Arrays.fill(rowOf, -1);
        for (int r = 0; r < vertices.length; r++) rowOf[vertices[r]] = r;
        setInterpolation(interpolation);
        readPolygons(flatUV);
    }

    private void setInterpolation(ContourInterpolation ip) {
        this.interpolation = ip;
        for (int p = 0; p < totalPolygon; p++) {
            int pr = slotRow[p];
            slotA[p] = ip.ctrlA(pr);
            slotB[p] = ip.ctrlB(pr);
            slotWB[p] = ip.weightB(pr);
        }
        full.setInterpolation(slotA, slotB, slotWB);
    }

    private void readPolygons(double[] flatUV) {
        full.readPositions(slotVertex, flatUV);
    }

    /**
     * Computes M.
     *
     * @param flatUV        #V by 2 flattened positions (valid at the region's vertices)
     * @param region        the region whose vertices are mapped
     * @param polygons      boundary polygons as vertex loops (outer border, inner contours), numbered
     *                      as {@code interpolation}'s polygon vertices, loop after loop
     * @param interpolation texture polygon as a function of the control points
     */
    public static BarycentricMapper precompute(double[] flatUV, MeshRegion region, List<int[]> polygons,
            ContourInterpolation interpolation) {
        return precompute(flatUV, polygons, interpolation, region.vertices(), region.meshVertexCount(), region.vertices());
    }

    /** M for the rows of {@code rowVertices} (sorted, a subset of the sorted {@code regionVertices}). */
    private static BarycentricMapper precompute(double[] flatUV, List<int[]> polygons, ContourInterpolation interpolation,
                                                int[] regionVertices, int nv, int[] rowVertices) {
        int total = 0;
        for (int[] p : polygons) total += p.length;
        if (total != interpolation.polygonVertexCount()) throw new IllegalArgumentException(total
                + " polygon vertices but the interpolation has " + interpolation.polygonVertexCount());
        int[] verts = rowVertices;
        int c = interpolation.controlCount();
        OrientedPolygons op = OrientedPolygons.of(flatUV, polygons, regionVertices, nv);
        BarycentricMapper bm = new BarycentricMapper(nv, verts, c, op.polyVertex(), op.polyRow(), op.polygonRowOf(), total, interpolation,
                flatUV);
        int[] all = new int[verts.length];
        for (int r = 0; r < all.length; r++) all[r] = r;
        bm.computeRows(all, all.length, flatUV, null, null);
        return bm;
    }

    /**
     * Writes row r of M into {@code out[off .. off + controls)} from the vertex's flat position, the
     * stored polygons and the interpolation: mean value weights for closed polygons
     * (Hormann–Floater 2006, Eq. 7, signed angles): {@code w_i = (tan(α_{i−1}/2) + tan(α_i/2)) / r_i},
     * α_i the signed angle at the point of polygon edge i→i+1, {@code tan(α/2) = 2A / (r_i r_{i+1} + s_i·s_{i+1})};
     * then {@code M_r = Σ_i (w_i / Σ w) C_i}. Three branch-free loops over the extended positions
     * (distances; tan(α_j/2) of every edge from its cross and dot products; the weights), then one
     * pair of sums per run of positions between the same two controls. {@code s}: the caller's
     * scratch (one per thread).
     */
    private void rowInto(int r, double[] flatUV, double[] out, int off, MeanValueKernel.Scratch s) {
        Arrays.fill(out, off, off + controls, 0);
        int v = vertices[r];
        int pr = polygonRowOf[v];
        if (pr >= 0) {
            out[off + interpolation.ctrlA(pr)] += 1 - interpolation.weightB(pr);
            out[off + interpolation.ctrlB(pr)] += interpolation.weightB(pr);
            return;
        }
        double sum = full.accumulate(flatUV[2 * v], flatUV[2 * v + 1], out, off, s);
        double inv = 1 / sum;
        for (int k = off, e = off + controls; k < e; k++) out[k] *= inv;
    }

    /**
     * Row r of M as {@link #rowInto}, from the drag split: the moving part exactly plus the fixed
     * part interpolated; false when the row had to be computed exactly (near the fixed polygon or off
     * the grid; a polygon row counts as split).
     */
    /**
     * A drag step's rows as UVs only (M's rows are not written: the drag ends with a fresh
     * {@link #precompute}): the moving part's sums over the controls, the fixed part's sums already
     * contracted with the control points ({@link DragRows#addFixedUv}), {@code uv = (Σ_k s_k T_k) / Σ_k s_k};
     * rows the split cannot serve are computed exactly, as in {@link #splitRowInto}.
     */
    private void uvOnlyBlock(int[] rows, int s0, int s1, double[] flatUV, double[] uv, DragRows split) {
        double[] out = new double[controls], fixed = new double[3], cur = current;
        MeanValueKernel.Scratch sc = new MeanValueKernel.Scratch(full.count);
        long exact = 0;
        for (int i = s0; i < s1; i++) {
            int r = rows[i], v = vertices[r];
            double x = flatUV[2 * v], y = flatUV[2 * v + 1];
            double su, sv, sum;
            if (polygonRowOf[v] < 0 && split.addFixedUv(x, y, fixed)) {
                Arrays.fill(out, 0);
                sum = fixed[2] + split.movingPart.accumulate(x, y, out, 0, sc);
                su = fixed[0];
                sv = fixed[1];
            } else {
                if (polygonRowOf[v] < 0) exact++;
                rowInto(r, flatUV, out, 0, sc); // normalised
                su = 0; sv = 0; sum = 1;
            }
            for (int k = 0; k < controls; k++) {
                su += out[k] * cur[2 * k];
                sv += out[k] * cur[2 * k + 1];
            }
            uv[2 * v] = su / sum;
            uv[2 * v + 1] = sv / sum;
        }
        exactRows.addAndGet(exact);
    }

    private boolean splitRowInto(int r, double[] flatUV, double[] out, int off, MeanValueKernel.Scratch s, DragRows split, double[] acc) {
        int v = vertices[r];
        double x = flatUV[2 * v], y = flatUV[2 * v + 1];
        if (polygonRowOf[v] >= 0) { rowInto(r, flatUV, out, off, s); return true; }
        Arrays.fill(out, off, off + controls, 0);
        double fixedSum = split.addFixed(x, y, out, off, acc);
        if (Double.isNaN(fixedSum)) { rowInto(r, flatUV, out, off, s); return false; }
        double sum = fixedSum + split.movingPart.accumulate(x, y, out, off, s);
        double inv = 1 / sum;
        for (int k = off, e = off + controls; k < e; k++) out[k] *= inv;
        return true;
    }

    /**
     * Recomputes the rows of M of the given vertices after a windowed re-flatten
     * ({@link LocalReflattener}): first re-reads the flat positions of all polygon vertices from
     * {@code flatUV} (their orientation from {@link #precompute} is kept), then each listed row
     * from its vertex's flat position. Vertices outside the region are ignored.
     *
     * <p>Exact for the listed rows (equal to a fresh {@link #precompute} on the same flattening).
     * The rows <em>not</em> listed keep their old coefficients: they depend on the flattening only
     * through the polygon, so they are exact when no polygon vertex moved in the flat domain, and
     * otherwise stale by the polygon's movement (a hole contour inside the window, e.g. the mouth
     * during a mouth drag: the staleness is measured in docs/benchmarks/reflatten.md). Call
     * {@link #precompute} again when the drag ends.
     */
    public void updateRows(int[] vertices, double[] flatUV) {
        updateRows(vertices, flatUV, interpolation);
    }

    /**
     * As {@link #updateRows(int[], double[])}, with a new interpolation of the same shape (e.g. the
     * chord lengths of a contour that the drag deformed); the rows not listed keep the old one.
     */
    public void updateRows(int[] vertices, double[] flatUV, ContourInterpolation interpolation) {
        updateRows(vertices, flatUV, interpolation, null);
    }

    /**
     * As {@link #updateRows(int[], double[], ContourInterpolation)}, and writes the listed
     * vertices' UVs into {@code uv} from the control points of the last {@link #map} (as
     * {@link #mapRows} would, but from the freshly computed rows while they are in cache); a drag
     * step's update and remap in one pass. {@code uv} null: rows only.
     */
    public void updateRows(int[] vertices, double[] flatUV, ContourInterpolation interpolation, double[] uv) {
        updateRows(vertices, flatUV, interpolation, uv, null);
    }

    /**
     * As {@link #updateRows(int[], double[], ContourInterpolation, double[])} during a windowed drag
     * whose flattening changes only at {@code window} (sorted mesh vertices, e.g.
     * {@link LocalReflattener#windowVertices()}; kept by identity between calls): each row's mean
     * value sums are split into the part of the polygon slots next to the window, computed exactly,
     * and the part of all other slots, which does not move during the drag and is interpolated from
     * a grid of exact evaluations over the window (cubic; {@link DragRows}: against the exact kernel
     * 0.0002–0.005 px at 512² on the 3k–51k heads, tested to 0.01 px); rows near that fixed polygon
     * part or off the grid are computed exactly. The
     * split is rebuilt when the window changes or when a slot outside it moved or changed its
     * interpolation (e.g. after the exact global flattening at the end of a drag). With {@code uv}
     * given, only the listed vertices' UVs are written, not their rows of M (the fixed part's grid
     * holds its sums contracted with the control points, 3 values per node instead of one per
     * control): M is stale for those rows until the next {@link #precompute}, as the drag's end does.
     * {@code window} null: every row exact, as the overload without it.
     */
    public void updateRows(int[] vertices, double[] flatUV, ContourInterpolation interpolation, double[] uv, int[] window) {
        if (uv != null && current == null) throw new IllegalStateException("map first");
        if (uv != null && uv.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices
                + " uv coordinates, got " + uv.length);
        if (flatUV.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices
                + " flat coordinates, got " + flatUV.length);
        if (interpolation.polygonVertexCount() != totalPolygon || interpolation.controlCount() != controls) {
            throw new IllegalArgumentException("interpolation has " + interpolation.polygonVertexCount() + " polygon vertices and "
                    + interpolation.controlCount()
                    + " controls, the mapper " + totalPolygon + " and " + controls);
        }
        boolean newInterpolation = interpolation != this.interpolation;
        if (newInterpolation) setInterpolation(interpolation);
        readPolygons(flatUV);
        if (window == null) {
            drag = null;
        } else if (drag == null || drag.moving != window || !drag.matches(slotVertex, flatUV, slotA, slotB, slotWB)) {
            drag = new DragRows(window, loopStart, slotVertex, slotA, slotB, slotWB, controls, meshVertices, flatUV);
            dragBuilds++;
        } else {
            drag.refresh(slotVertex, flatUV, slotA, slotB, slotWB, newInterpolation);
        }
        int[] rows = new int[vertices.length];
        int n = 0;
        for (int v : vertices) {
            int r = v >= 0 && v < meshVertices ? rowOf[v] : -1;
            if (r >= 0) rows[n++] = r;
        }
        // rows computed into a row-major block, then written column by column: the rows of a
        // window are scattered over M's columns, one cache line per entry if written row by row.
        // Blocks are independent (distinct rows of M, own scratch), so large updates run them in
        // parallel on the common fork-join pool.
        DragRows split = window == null ? null : drag;
        if (split != null) {
            double[] xy = new double[2 * n];
            for (int i = 0; i < n; i++) { int v = this.vertices[rows[i]]; xy[2 * i] = flatUV[2 * v]; xy[2 * i + 1] = flatUV[2 * v + 1]; }
            if (uv != null) split.useControlPoints(current);
            split.prepare(xy, n, full.count, controls);
        }
        exactRows.set(0);
        computeRows(rows, n, flatUV, uv, split);
        lastExactRows = exactRows.get();
        lastSplitRows = split == null ? 0 : n - lastExactRows;
    }

    /** Rows of the last {@link #updateRows} computed over every polygon slot (all of them without a window). */
    public long lastExactRowCount() { return lastExactRows; }
    /** Rows of the last {@link #updateRows} with a window whose fixed polygon part was interpolated. */
    public long lastSplitRowCount() { return lastSplitRows; }
    /** How many moving/fixed splits {@link #updateRows} with a window has built (a new window, or the fixed part moved). */
    public int dragSplitBuilds() { return dragBuilds; }
    /** Polygon slots in the moving part of the current split (0 without one). */
    public int dragMovingSlots() { return drag == null ? 0 : drag.movingSlots(); }
    /** Grid nodes of the fixed part evaluated so far in the current split. */
    public long dragGridNodes() { return drag == null ? 0 : drag.nodesComputed(); }

    /** Rows {@code rows[0..count)} (row indices) of M, in blocks, in parallel when there are many; their UVs too if uv is given. */
    private void computeRows(int[] rows, int count, double[] flatUV, double[] uv, DragRows split) {
        int nb = (count + ROW_BLOCK - 1) / ROW_BLOCK;
        IntStream blocks = IntStream.range(0, nb);
        if (count >= PARALLEL_MIN_ROWS) blocks = blocks.parallel();
        blocks.forEach(bi -> updateBlock(rows, bi * ROW_BLOCK, Math.min(count, (bi + 1) * ROW_BLOCK), flatUV, uv, split));
    }

    private void updateBlock(int[] rows, int s0, int s1, double[] flatUV, double[] uv, DragRows split) {
        if (split != null && uv != null) { uvOnlyBlock(rows, s0, s1, flatUV, uv, split); return; }
        double[] tmp = new double[(s1 - s0) * controls];
        MeanValueKernel.Scratch sc = new MeanValueKernel.Scratch(full.count);
        int nRows = this.vertices.length;
        if (split == null) {
            for (int i = s0; i < s1; i++) rowInto(rows[i], flatUV, tmp, (i - s0) * controls, sc);
        } else {
            double[] acc = new double[split.fixedControlCount()];
            long exact = 0;
            for (int i = s0; i < s1; i++) if (!splitRowInto(rows[i], flatUV, tmp, (i - s0) * controls, sc, split, acc)) exact++;
            exactRows.addAndGet(exact);
        }
        for (int k = 0; k < controls; k++) {
            int off = k * nRows;
            for (int i = s0; i < s1; i++) m[off + rows[i]] = tmp[(i - s0) * controls + k];
        }
        if (uv == null) return;
        double[] cur = current;
        for (int i = s0; i < s1; i++) {
            double su = 0, sv = 0;
            for (int k = 0, o = (i - s0) * controls; k < controls; k++, o++) {
                su += tmp[o] * cur[2 * k];
                sv += tmp[o] * cur[2 * k + 1];
            }
            int v = vertices[rows[i]];
            uv[2 * v] = su;
            uv[2 * v + 1] = sv;
        }
    }

    /**
     * Writes the UVs of the listed vertices from the control points of the last {@link #map} /
     * {@link #moveControl} (the remap of a window after {@link #updateRows}); O(#listed × #controls).
     */
    public void mapRows(int[] vertices, double[] uv) {
        if (current == null) throw new IllegalStateException("map first");
        if (uv.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices
                + " uv coordinates, got " + uv.length);
        int n = this.vertices.length;
        for (int v : vertices) {
            int r = v >= 0 && v < meshVertices ? rowOf[v] : -1;
            if (r < 0) continue;
            double su = 0, sv = 0;
            for (int k = 0, off = r; k < controls; k++, off += n) {
                double c = m[off];
                su += c * current[2 * k];
                sv += c * current[2 * k + 1];
            }
            uv[2 * v] = su;
            uv[2 * v + 1] = sv;
        }
    }

    /** Writes the UVs of the region's vertices (#V by 2 {@code uv}) from #controls by 2 texture points: UV = M · T. */
    public void map(double[] controlPoints, double[] uv) {
        if (controlPoints.length != 2 * controls) throw new IllegalArgumentException("expected " + 2 * controls
                + " control coordinates, got " + controlPoints.length);
        if (uv.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices
                + " uv coordinates, got " + uv.length);
        current = controlPoints.clone();
        int n = vertices.length;
        for (int r = 0; r < n; r++) { uv[2 * vertices[r]] = 0; uv[2 * vertices[r] + 1] = 0; }
        for (int k = 0; k < controls; k++) {
            double tu = controlPoints[2 * k], tv = controlPoints[2 * k + 1];
            int off = k * n;
            for (int r = 0; r < n; r++) {
                double c = m[off + r];
                int v = vertices[r];
                uv[2 * v] += c * tu;
                uv[2 * v + 1] += c * tv;
            }
        }
    }

    /**
     * Moves control point k to (u, v) and updates {@code uv} (as written by the last {@link #map})
     * by the rank-one change {@code M[:,k] · Δ}.
     */
    public void moveControl(int k, double u, double v, double[] uv) {
        if (current == null) throw new IllegalStateException("map first");
        double du = u - current[2 * k], dv = v - current[2 * k + 1];
        current[2 * k] = u;
        current[2 * k + 1] = v;
        int n = vertices.length, off = k * n;
        for (int r = 0; r < n; r++) {
            double c = m[off + r];
            if (c == 0) continue;
            int vert = vertices[r];
            uv[2 * vert] += c * du;
            uv[2 * vert + 1] += c * dv;
        }
    }

    /**
     * As {@link #updateRows(int[], double[], ContourInterpolation)}, for callers that hold the
     * polygons: they must be the ones given to {@link #precompute} (same loops, same order).
     */
    public void updateRows(double[] flatUV, List<int[]> polygons, ContourInterpolation interpolation, int[] rowVertices) {
        updateRows(rowVertices, flatUV, interpolation);
    }

    /** Coefficient M(vertex, control); 0 for a vertex outside the region. */
    public double coefficient(int vertex, int control) {
        int r = Arrays.binarySearch(vertices, vertex);
        return r < 0 ? 0 : m[control * vertices.length + r];
    }

    public int controlCount() { return controls; }
    /** The mapped (region) vertices, sorted (a copy). */
    public int[] vertices() { return vertices.clone(); }
}
