package org.facefit.param;

import java.util.Arrays;
import java.util.stream.IntStream;

/**
 * Rows of M during a windowed drag ({@link BarycentricMapper#updateRows(int[], double[], ContourInterpolation, double[], int[])}):
 * the mean value sums of a row (Hormann–Floater 2006, Eq. 7) split into a <em>moving</em> part —
 * the polygon slots whose weight depends on a vertex the drag window may move (the slot's vertex or
 * a loop neighbour in the window, e.g. the whole mouth loop) — computed exactly every step, and a
 * <em>fixed</em> part — every other slot (the face border, the eyes): its three vertices and its
 * interpolation weights do not change during the drag, so its sums depend only on the row's own flat
 * position p and are smooth away from the fixed polygon. They are interpolated from a grid over the
 * window's flat bounding box (tensor-product cubic Lagrange interpolation on 4 × 4 nodes, error
 * O((h/d)^4) for node spacing h and distance d to the fixed polygon); grid nodes are computed
 * exactly on first use. A row whose 4 × 4 nodes are not all farther than {@link #NEAR_CELLS} cells
 * from the fixed polygon, or outside the grid, is computed exactly over all slots. Then both parts
 * are added and divided by their total, as a full row.
 *
 * <p>Valid while the fixed slots keep their flat positions and interpolation ({@link #matches}
 * checks both, bit for bit; the caller builds a new one when not, e.g. after the exact global
 * flattening of {@code endDrag}).
 */
final class DragRows {
    /** Grid cells along the longer side of the window's flat bounding box. */
    static final int GRID_CELLS = 160;
    /** A grid node is used only when the fixed polygon is farther from it than this many cells. */
    static final double NEAR_CELLS = 5;
    /** Cells of padding around the window's bounding box (rows move a little during a drag). */
    private static final int PAD_CELLS = 4;
    private static final byte UNKNOWN = 0, GOOD = 1, BAD = 2;
    private static final int NODE_BLOCK = 128;

    final int[] moving;                 // the window's vertices (the identity the caller keys on)
    final MeanValueKernel movingPart, fixedPart;
    private final int[] fixedControls;  // controls the fixed part feeds (compact order)
    private final int ks;
    private final double[] fixedX, fixedY;
    private final int[] fixedSlots;
    private final int[] fixA, fixB;
    private final double[] fixWB;
    private final double halfEdge;
    private final double x0, y0, h;
    private final int nx, ny;
    private final double[] values;      // node-major: values[node · ks + q]
    private final byte[] state;
    // per node the fixed sums contracted with the texture points T (Σ_q s_q·T_q, Σ_q s_q): a drag step
    // needs only a row's UV, 3 values to interpolate instead of ks
    private double[] uvValues;          // node-major: 3 per node (u, v, weight)
    private double[] uvFor;             // the control points uvValues were made with (null: none)
    private long nodesComputed;

    DragRows(int[] moving, int[] loopStart, int[] slotVertex, int[] slotA, int[] slotB, double[] slotWB,
             int controls, int meshVertices, double[] flatUV) {
        this.moving = moving;
        boolean[] inWindow = new boolean[meshVertices];
        for (int v : moving) if (v >= 0 && v < meshVertices) inWindow[v] = true;
        int slots = slotVertex.length;
        boolean[] mov = new boolean[slots], fix = new boolean[slots];
        for (int l = 0; l + 1 < loopStart.length; l++) {
            int b = loopStart[l], len = loopStart[l + 1] - b;
            for (int k = 0; k < len; k++) {
                int p = b + k, pp = b + (k - 1 + len) % len, pn = b + (k + 1) % len;
                mov[p] = inWindow[slotVertex[p]] || inWindow[slotVertex[pp]] || inWindow[slotVertex[pn]];
                fix[p] = !mov[p];
            }
        }
        movingPart = new MeanValueKernel(loopStart, mov);
        fixedPart = new MeanValueKernel(loopStart, fix);
        movingPart.readPositions(slotVertex, flatUV);
        fixedPart.readPositions(slotVertex, flatUV);
        movingPart.setInterpolation(slotA, slotB, slotWB);
        fixedPart.setInterpolation(slotA, slotB, slotWB);
        fixedX = fixedPart.ex.clone();
        fixedY = fixedPart.ey.clone();
        int nf = 0;
        for (boolean f : fix) if (f) nf++;
        fixedSlots = new int[nf];
        fixA = new int[nf]; fixB = new int[nf]; fixWB = new double[nf];
        boolean[] feeds = new boolean[controls];
        for (int p = 0, i = 0; p < slots; p++) {
            if (!fix[p]) continue;
            fixedSlots[i] = p; fixA[i] = slotA[p]; fixB[i] = slotB[p]; fixWB[i] = slotWB[p]; i++;
            feeds[slotA[p]] = true; feeds[slotB[p]] = true;
        }
        int c = 0;
        for (boolean f : feeds) if (f) c++;
        fixedControls = new int[c];
        for (int k = 0, i = 0; k < controls; k++) if (feeds[k]) fixedControls[i++] = k;
        ks = c;
        halfEdge = fixedPart.longestEdge() / 2;
        double minX = Double.POSITIVE_INFINITY, minY = minX, maxX = Double.NEGATIVE_INFINITY, maxY = maxX;
        for (int v : moving) {
            if (v < 0 || v >= meshVertices) continue;
            minX = Math.min(minX, flatUV[2 * v]); maxX = Math.max(maxX, flatUV[2 * v]);
            minY = Math.min(minY, flatUV[2 * v + 1]); maxY = Math.max(maxY, flatUV[2 * v + 1]);
        }
        if (!(maxX >= minX)) { minX = maxX = minY = maxY = 0; }
        double side = Math.max(Math.max(maxX - minX, maxY - minY), 1e-9);
        h = side / GRID_CELLS;
        x0 = minX - PAD_CELLS * h;
        y0 = minY - PAD_CELLS * h;
        nx = (int) Math.ceil((maxX - minX) / h) + 2 * PAD_CELLS + 1;
        ny = (int) Math.ceil((maxY - minY) / h) + 2 * PAD_CELLS + 1;
        values = new double[nx * ny * ks];
        state = new byte[nx * ny];
    }

    /** Whether the fixed slots still have the flat positions and interpolation this was built with. */
    boolean matches(int[] slotVertex, double[] flatUV, int[] slotA, int[] slotB, double[] slotWB) {
        int[] sl = fixedPart.slot;
        for (int i = 0; i < sl.length; i++) {
            int v = slotVertex[sl[i]];
            if (flatUV[2 * v] != fixedX[i] || flatUV[2 * v + 1] != fixedY[i]) return false;
        }
        for (int i = 0; i < fixedSlots.length; i++) {
            int p = fixedSlots[i];
            if (slotA[p] != fixA[i] || slotB[p] != fixB[i] || slotWB[p] != fixWB[i]) return false;
        }
        return true;
    }

    /** The moving part's current flat positions and interpolation. */
    void refresh(int[] slotVertex, double[] flatUV, int[] slotA, int[] slotB, double[] slotWB, boolean newInterpolation) {
        movingPart.readPositions(slotVertex, flatUV);
        if (newInterpolation) movingPart.setInterpolation(slotA, slotB, slotWB);
    }

    /** Cell of a point: the index of the node at or below it on each axis, or −1 when its 4 × 4 stencil leaves the grid. */
    private int cell(double x, double y) {
        double fx = (x - x0) / h, fy = (y - y0) / h;
        if (!(fx >= 1 && fy >= 1)) return -1;
        int ix = (int) fx, iy = (int) fy;
        if (ix + 2 >= nx || iy + 2 >= ny) return -1;
        return iy * nx + ix;
    }

    /**
     * Computes (in parallel when many) the grid nodes the given points need that are not known yet.
     * {@code xy}: the points' flat positions, interleaved; {@code count} points.
     */
    void prepare(double[] xy, int count, int scratchSize, int controls) {
        int[] need = new int[64];
        int nn = 0;
        for (int i = 0; i < count; i++) {
            int c = cell(xy[2 * i], xy[2 * i + 1]);
            if (c < 0) continue;
            for (int b = -1; b <= 2; b++) {
                for (int a = -1; a <= 2; a++) {
                    int node = c + b * nx + a;
                    if (state[node] != UNKNOWN) continue;
                    state[node] = BAD; // claimed; set below
                    if (nn == need.length) need = Arrays.copyOf(need, 2 * nn);
                    need[nn++] = node;
                }
            }
        }
        if (nn == 0) return;
        final int[] list = need;
        final int total = nn;
        int blocks = (total + NODE_BLOCK - 1) / NODE_BLOCK;
        IntStream s = IntStream.range(0, blocks);
        if (blocks > 1) s = s.parallel();
        s.forEach(bi -> {
            MeanValueKernel.Scratch sc = new MeanValueKernel.Scratch(scratchSize);
            double[] tmp = new double[controls];
            for (int i = bi * NODE_BLOCK, e = Math.min(total, (bi + 1) * NODE_BLOCK); i < e; i++) computeNode(list[i], sc, tmp);
        });
        nodesComputed += total;
    }

    private void computeNode(int node, MeanValueKernel.Scratch sc, double[] tmp) {
        double x = x0 + (node % nx) * h, y = y0 + (node / nx) * h;
        Arrays.fill(tmp, 0);
        fixedPart.accumulate(x, y, tmp, 0, sc);
        double d = fixedPart.nearest(sc) - halfEdge;
        for (int q = 0; q < ks; q++) values[node * ks + q] = tmp[fixedControls[q]];
        if (uvFor != null) contract(node);
        state[node] = d > NEAR_CELLS * h ? GOOD : BAD;
    }

    /** uvValues of one node from its values and {@link #uvFor}. */
    private void contract(int node) {
        double su = 0, sv = 0, sw = 0;
        for (int q = 0; q < ks; q++) {
            double val = values[node * ks + q];
            int k = fixedControls[q];
            su += val * uvFor[2 * k];
            sv += val * uvFor[2 * k + 1];
            sw += val;
        }
        uvValues[3 * node] = su;
        uvValues[3 * node + 1] = sv;
        uvValues[3 * node + 2] = sw;
    }

    /**
     * The texture control points (#controls by 2) the UV-only interpolation ({@link #addFixedUv})
     * contracts with; a change recontracts the nodes computed so far (O(#nodes · ks)).
     */
    void useControlPoints(double[] controlPoints) {
        if (uvFor != null && Arrays.equals(uvFor, controlPoints)) return;
        uvFor = controlPoints.clone();
        if (uvValues == null) uvValues = new double[3 * state.length];
        for (int node = 0; node < state.length; node++) if (state[node] == GOOD) contract(node);
    }

    /**
     * The fixed part's interpolated sums at (x, y) contracted with the control points of
     * {@link #useControlPoints}: {@code out[0..2] = (Σ s_q·T_q.u, Σ s_q·T_q.v, Σ s_q)}; false (nothing
     * written) when the point must be computed exactly. {@link #prepare} first.
     */
    boolean addFixedUv(double x, double y, double[] out) {
        int c = cell(x, y);
        if (c < 0) return false;
        for (int b = -1; b <= 2; b++) for (int a = -1; a <= 2; a++) if (state[c + b * nx + a] != GOOD) return false;
        double tx = (x - x0) / h - (c % nx), ty = (y - y0) / h - (c / nx);
        double xm = tx - 1, x2 = tx - 2, xp = tx + 1, ym = ty - 1, y2 = ty - 2, yp = ty + 1;
        double[] lx = {-tx * xm * x2 / 6, xp * xm * x2 / 2, -xp * tx * x2 / 2, xp * tx * xm / 6};
        double[] ly = {-ty * ym * y2 / 6, yp * ym * y2 / 2, -yp * ty * y2 / 2, yp * ty * ym / 6};
        double su = 0, sv = 0, sw = 0;
        double[] val = uvValues;
        for (int b = 0; b < 4; b++) {
            int o = 3 * (c - nx - 1 + b * nx);
            for (int a = 0; a < 4; a++, o += 3) {
                double w = ly[b] * lx[a];
                su += w * val[o];
                sv += w * val[o + 1];
                sw += w * val[o + 2];
            }
        }
        out[0] = su;
        out[1] = sv;
        out[2] = sw;
        return true;
    }

    /**
     * Adds the fixed part's interpolated sums at (x, y) to {@code out[off + control]} and returns
     * their total; NaN (nothing added) when the point must be computed exactly. {@link #prepare} first.
     */
    double addFixed(double x, double y, double[] out, int off, double[] acc) {
        int c = cell(x, y);
        if (c < 0) return Double.NaN;
        for (int b = -1; b <= 2; b++) for (int a = -1; a <= 2; a++) if (state[c + b * nx + a] != GOOD) return Double.NaN;
        double tx = (x - x0) / h - (c % nx), ty = (y - y0) / h - (c / nx);
        // cubic Lagrange weights of the nodes −1, 0, 1, 2 at t ∈ [0, 1)
        double xm = tx - 1, x2 = tx - 2, xp = tx + 1, ym = ty - 1, y2 = ty - 2, yp = ty + 1;
        double lx0 = -tx * xm * x2 / 6, lx1 = xp * xm * x2 / 2, lx2 = -xp * tx * x2 / 2, lx3 = xp * tx * xm / 6;
        double ly0 = -ty * ym * y2 / 6, ly1 = yp * ym * y2 / 2, ly2 = -yp * ty * y2 / 2, ly3 = yp * ty * ym / 6;
        double[] val = values;
        int k = ks, row = nx * k;
        int o0 = (c - nx - 1) * k;
        for (int q = 0; q < k; q++) acc[q] = 0;
        for (int b = 0; b < 4; b++) {
            double wy = b == 0 ? ly0 : b == 1 ? ly1 : b == 2 ? ly2 : ly3;
            double w0 = wy * lx0, w1 = wy * lx1, w2 = wy * lx2, w3 = wy * lx3;
            int o = o0 + b * row;
            for (int q = 0; q < k; q++) {
                acc[q] += w0 * val[o + q] + w1 * val[o + k + q] + w2 * val[o + 2 * k + q] + w3 * val[o + 3 * k + q];
            }
        }
        double sum = 0;
        for (int q = 0; q < k; q++) { out[off + fixedControls[q]] += acc[q]; sum += acc[q]; }
        return sum;
    }

    int fixedControlCount() { return ks; }
    /** Grid nodes computed so far (each one exact evaluation of the fixed part). */
    long nodesComputed() { return nodesComputed; }
    /** Polygon slots in the moving part. */
    int movingSlots() { int n = 0; for (boolean r : movingPart.real) if (r) n++; return n; }
    /** Node spacing of the grid (flat units). */
    double spacing() { return h; }
}
