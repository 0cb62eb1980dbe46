package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * Geometric nested dissection: recursively split the unknowns at the median of their positions
 * along the widest axis; the vertices of the lower half that touch the upper half form the
 * separator. Order: lower half, upper half (each recursively), separator last — so the factor's
 * fill stays inside the blocks (George 1973 on grids; for mesh Laplacians a near-optimal ordering).
 *
 * <p>Needs one position per unknown: {@code coords} is #unknowns by {@code dim}, row-major.
 * Parts of at most {@link #leafSize()} unknowns keep their natural order, which costs little fill
 * at that size.
 */
public final class GeometricNestedDissection implements Ordering {
    private final double[] coords;
    private final int dim;
    private final int leafSize;

    /** Positions of the unknowns: #unknowns by dim (1..3), row-major; leaves of 32 unknowns. */
    public GeometricNestedDissection(double[] coords, int dim) {
        this(coords, dim, 32);
    }

    public GeometricNestedDissection(double[] coords, int dim, int leafSize) {
        if (dim < 1 || coords.length % dim != 0) throw new IllegalArgumentException("coords length " + coords.length
                + " is not a multiple of dim " + dim);
        if (leafSize < 1) throw new IllegalArgumentException("leafSize must be positive: " + leafSize);
        this.coords = coords;
        this.dim = dim;
        this.leafSize = leafSize;
    }

    public int leafSize() { return leafSize; }

    @Override
    public int[] order(DMatrixSparseCSC a) {
        SymmetricGraph g = SymmetricGraph.of(a);
        if (coords.length / dim != g.n) {
            throw new IllegalArgumentException(g.n + " unknowns but " + coords.length / dim + " positions");
        }
        int[] verts = new int[g.n];
        for (int i = 0; i < g.n; i++) verts[i] = i;
        int[] side = new int[g.n];
        Arrays.fill(side, -1);
        int[] perm = new int[g.n];
        int[] cursor = {0};
        dissect(g, verts, 0, g.n, side, perm, cursor, new int[g.n]);
        return perm;
    }

    /** Orders verts[from, to) into perm at cursor. */
    private void dissect(SymmetricGraph g, int[] verts, int from, int to, int[] side, int[] perm, int[] cursor, int[] tmp) {
        int m = to - from;
        if (m <= leafSize) {
            for (int k = from; k < to; k++) perm[cursor[0]++] = verts[k];
            return;
        }
        int axis = 0;
        double widest = -1;
        for (int d = 0; d < dim; d++) {
            double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
            for (int k = from; k < to; k++) {
                double c = coords[verts[k] * dim + d];
                lo = Math.min(lo, c);
                hi = Math.max(hi, c);
            }
            if (hi - lo > widest) { widest = hi - lo; axis = d; }
        }
        int mid = from + m / 2;
        select(verts, from, to - 1, mid, axis);
        for (int k = from; k < mid; k++) side[verts[k]] = 0;
        for (int k = mid; k < to; k++) side[verts[k]] = 1;
        // separator: lower-half vertices with an upper-half neighbour
        int lowEnd = from, sepCount = 0;
        for (int k = from; k < mid; k++) {
            int v = verts[k];
            boolean touches = false;
            for (int p = g.start[v]; p < g.start[v + 1] && !touches; p++) touches = side[g.adj[p]] == 1;
            if (touches) tmp[sepCount++] = v; else verts[lowEnd++] = v;
        }
        int[] sep = Arrays.copyOf(tmp, sepCount);
        for (int k = from; k < to; k++) side[verts[k]] = -1;
        for (int v : sep) side[v] = -1;
        // move the upper half down to follow the lower half without the separator
        int upStart = lowEnd;
        for (int k = mid; k < to; k++) verts[upStart + (k - mid)] = verts[k];
        int upEnd = upStart + (to - mid);
        // both parts are strictly smaller than m, so the recursion ends
        dissect(g, verts, from, lowEnd, side, perm, cursor, tmp);
        dissect(g, verts, upStart, upEnd, side, perm, cursor, tmp);
        for (int v : sep) perm[cursor[0]++] = v;
    }

    /** Quickselect: puts the k-th smallest (by coordinate along axis) at index k. */
    private void select(int[] a, int lo, int hi, int k, int axis) {
        while (hi > lo) {
            double pivot = coords[a[(lo + hi) >>> 1] * dim + axis];
            int i = lo, j = hi;
            while (i <= j) {
                while (coords[a[i] * dim + axis] < pivot) i++;
                while (coords[a[j] * dim + axis] > pivot) j--;
                if (i <= j) { int t = a[i]; a[i] = a[j]; a[j] = t; i++; j--; }
            }
            if (k <= j) hi = j; else if (k >= i) lo = i; else return;
        }
    }
}
