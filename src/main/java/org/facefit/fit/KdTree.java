package org.facefit.fit;

/**
 * A static 3-d tree over #P × 3 points for nearest-neighbour queries (ICP correspondences). Built once
 * in O(P log P) by median splits on the widest axis; a query visits O(log P) nodes on average.
 */
public final class KdTree {
    private final double[] pts;
    private final int[] idx;
    private final int[] axis;
    private static final int LEAF = 8;

    public KdTree(double[] points) {
        this.pts = points;
        int n = points.length / 3;
        idx = new int[n];
        for (int i = 0; i < n; i++) idx[i] = i;
        axis = new int[Math.max(1, n)];
        build(0, n);
    }

    public int size() {
        return idx.length;
    }

    private void build(int lo, int hi) {
        if (hi - lo <= LEAF) return;
        double[] min = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE},
                max = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = lo; i < hi; i++) {
            for (int a = 0; a < 3; a++) {
                double v = pts[3 * idx[i] + a];
                min[a] = Math.min(min[a], v);
                max[a] = Math.max(max[a], v);
            }
        }
        int ax = 0;
        for (int a = 1; a < 3; a++) if (max[a] - min[a] > max[ax] - min[ax]) ax = a;
        int mid = (lo + hi) >>> 1;
        select(lo, hi - 1, mid, ax);
        axis[mid] = ax;
        build(lo, mid);
        build(mid + 1, hi);
    }

    /** Quickselect: idx[k] gets the k-th smallest along ax, smaller ones before it. */
    private void select(int lo, int hi, int k, int ax) {
        while (hi > lo) {
            double pivot = pts[3 * idx[(lo + hi) >>> 1] + ax];
            int i = lo, j = hi;
            while (i <= j) {
                while (pts[3 * idx[i] + ax] < pivot) i++;
                while (pts[3 * idx[j] + ax] > pivot) j--;
                if (i <= j) {
                    int t = idx[i];
                    idx[i] = idx[j];
                    idx[j] = t;
                    i++;
                    j--;
                }
            }
            if (k <= j) hi = j;
            else if (k >= i) lo = i;
            else return;
        }
    }

    /** The index of the point nearest (x, y, z); its squared distance into {@code dist2Out[0]} if non-null. */
    public int nearest(double x, double y, double z, double[] dist2Out) {
        double[] best = {Double.MAX_VALUE};
        int[] bi = {-1};
        search(0, idx.length, x, y, z, best, bi);
        if (dist2Out != null) dist2Out[0] = best[0];
        return bi[0];
    }

    private void search(int lo, int hi, double x, double y, double z, double[] best, int[] bi) {
        if (hi - lo <= LEAF) {
            for (int i = lo; i < hi; i++) {
                int p = idx[i];
                double dx = pts[3 * p] - x, dy = pts[3 * p + 1] - y, dz = pts[3 * p + 2] - z;
                double d = dx * dx + dy * dy + dz * dz;
                if (d < best[0]) {
                    best[0] = d;
                    bi[0] = p;
                }
            }
            return;
        }
        int mid = (lo + hi) >>> 1;
        int p = idx[mid];
        int ax = axis[mid];
        double q = ax == 0 ? x : ax == 1 ? y : z;
        double diff = q - pts[3 * p + ax];
        double dx = pts[3 * p] - x, dy = pts[3 * p + 1] - y, dz = pts[3 * p + 2] - z;
        double d = dx * dx + dy * dy + dz * dz;
        if (d < best[0]) {
            best[0] = d;
            bi[0] = p;
        }
        if (diff < 0) {
            search(lo, mid, x, y, z, best, bi);
            if (diff * diff < best[0]) search(mid + 1, hi, x, y, z, best, bi);
        } else {
            search(mid + 1, hi, x, y, z, best, bi);
            if (diff * diff < best[0]) search(lo, mid, x, y, z, best, bi);
        }
    }
}
