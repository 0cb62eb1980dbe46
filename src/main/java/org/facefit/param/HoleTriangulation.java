package org.facefit.param;


/**
 * Closes a hole of a region (a mouth or eye opening) by a triangulation of its own boundary loop,
 * without new vertices: the loop is projected onto its best-fit plane (Newell normal) and cut into
 * triangles by ear clipping. Used for the flattening of §4.3 instead of a fan to a virtual centroid
 * vertex: a fan to the centroid of a thin, sharp-cornered slit (the mouth: about 28° at the corners
 * in 3D) opens the flattened corners to more than 100°, and the mean value map of that flat
 * polygon onto the texture's sharp corner folds the triangle fans there. Triangles spanning the slit
 * keep the mean value weights of the corner vertices close to those of closed skin, so the flat
 * hole keeps its 3D corner angles.
 */
public final class HoleTriangulation {
    private HoleTriangulation() {}

    /**
     * Triangles (#T by 3 vertex ids, flat) filling the loop, oriented so each loop edge a→b of
     * {@code loop} appears as b→a in the fill (the fill continues a region in which the loop runs a→b).
     *
     * @param positions #V by 3
     * @param loop      the hole's vertex loop (≥ 3 vertices), as it runs in the region's triangles
     * @throws IllegalArgumentException when the projected loop has no ear (not a simple polygon)
     */
    public static int[] fill(double[] positions, int[] loop) {
        int n = loop.length;
        if (n < 3) throw new IllegalArgumentException("a hole loop needs at least 3 vertices, got " + n);
        // Newell normal and centroid
        double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
        for (int k = 0; k < n; k++) {
            int a = 3 * loop[k], b = 3 * loop[(k + 1) % n];
            nx += (positions[a + 1] - positions[b + 1]) * (positions[a + 2] + positions[b + 2]);
            ny += (positions[a + 2] - positions[b + 2]) * (positions[a] + positions[b]);
            nz += (positions[a] - positions[b]) * (positions[a + 1] + positions[b + 1]);
            cx += positions[a]; cy += positions[a + 1]; cz += positions[a + 2];
        }
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (len == 0) throw new IllegalArgumentException("degenerate hole loop");
        nx /= len; ny /= len; nz /= len;
        // in-plane axes e1, e2 with (e1, e2, n) right-handed: the loop then runs counter-clockwise in (e1, e2)
        double ax = Math.abs(nx) < 0.9 ? 1 : 0, ay = ax == 1 ? 0 : 1;
        double e1x = ay * nz, e1y = -ax * nz, e1z = ax * ny - ay * nx;
        double l1 = Math.sqrt(e1x * e1x + e1y * e1y + e1z * e1z);
        e1x /= l1; e1y /= l1; e1z /= l1;
        double e2x = ny * e1z - nz * e1y, e2y = nz * e1x - nx * e1z, e2z = nx * e1y - ny * e1x;
        double[] px = new double[n], py = new double[n];
        for (int k = 0; k < n; k++) {
            int a = 3 * loop[k];
            double dx = positions[a] - cx / n, dy = positions[a + 1] - cy / n, dz = positions[a + 2] - cz / n;
            px[k] = dx * e1x + dy * e1y + dz * e1z;
            py[k] = dx * e2x + dy * e2y + dz * e2z;
        }
        // ear clipping with the ears kept up to date: a clip changes the triangles of the clipped
        // vertex's two neighbours only, and takes one vertex out of every other triangle's count of
        // vertices inside it; O(n²) in all instead of O(n³). The ear chosen at each step is the
        // same as a full rescan's: the best quality, ties to the first remaining loop index.
        int[] prev = new int[n], next = new int[n], inside = new int[n];
        boolean[] convex = new boolean[n];
        double[] quality = new double[n];
        for (int k = 0; k < n; k++) { prev[k] = (k + n - 1) % n; next[k] = (k + 1) % n; }
        for (int k = 0; k < n; k++) ear(px, py, prev, next, k, k, convex, inside, quality);
        int[] out = new int[3 * (n - 2)];
        int w = 0, first = 0;
        for (int m = n; m > 3; m--) {
            int best = -1;
            double bestQ = Double.NEGATIVE_INFINITY;
            // from the smallest remaining index, the list runs through the others in increasing order
            for (int c = first, i = 0; i < m; c = next[c], i++) {
                if (convex[c] && inside[c] == 0 && quality[c] > bestQ) { bestQ = quality[c]; best = c; }
            }
            if (best < 0) throw new IllegalArgumentException("hole loop of " + n + " vertices is not a simple polygon in its plane");
            int p = prev[best], q = next[best];
            w = emit(out, w, loop, p, best, q);
            next[p] = q;
            prev[q] = p;
            if (best == first) first = q;
            for (int c = next[q]; c != p; c = next[c]) {
                if (convex[c] && inside[c] > 0 && contains(px, py, prev[c], c, next[c], best)) inside[c]--;
            }
            ear(px, py, prev, next, p, first, convex, inside, quality);
            ear(px, py, prev, next, q, first, convex, inside, quality);
        }
        int a0 = first, a1 = next[a0], a2 = next[a1];
        int[] last = sort3(a0, a1, a2);
        emit(out, w, loop, last[0], last[1], last[2]);
        return out;
    }

    /**
     * Whether vertex c (between its current neighbours) is convex, how many other remaining vertices
     * lie in its triangle (from {@code start} around the remaining loop), and its triangle's quality.
     */
    private static void ear(double[] px, double[] py, int[] prev, int[] next, int c, int start, boolean[] convex, int[] inside,
                            double[] quality) {
        int p = prev[c], q = next[c];
        double cross = (px[c] - px[p]) * (py[q] - py[p]) - (py[c] - py[p]) * (px[q] - px[p]);
        convex[c] = cross > 0; // reflex or flat otherwise
        inside[c] = 0;
        if (!convex[c]) return;
        int count = 0;
        int r = start;
        do {
            if (r != p && r != c && r != q && contains(px, py, p, c, q, r)) count++;
            r = next[r];
        } while (r != start);
        inside[c] = count;
        // prefer the ear with the largest smallest angle (well-shaped triangles)
        quality[c] = minAngle(px, py, p, c, q);
    }

    private static int[] sort3(int a, int b, int c) {
        int[] t = {a, b, c};
        java.util.Arrays.sort(t);
        return t;
    }

    /** Writes triangle (p, c, q) of the counter-clockwise loop reversed, so its edges run against the loop. */
    private static int emit(int[] out, int w, int[] loop, int p, int c, int q) {
        out[w++] = loop[q];
        out[w++] = loop[c];
        out[w++] = loop[p];
        return w;
    }

    private static boolean contains(double[] x, double[] y, int a, int b, int c, int r) {
        double d1 = (x[b] - x[a]) * (y[r] - y[a]) - (y[b] - y[a]) * (x[r] - x[a]);
        double d2 = (x[c] - x[b]) * (y[r] - y[b]) - (y[c] - y[b]) * (x[r] - x[b]);
        double d3 = (x[a] - x[c]) * (y[r] - y[c]) - (y[a] - y[c]) * (x[r] - x[c]);
        return d1 >= 0 && d2 >= 0 && d3 >= 0;
    }

    private static double minAngle(double[] x, double[] y, int a, int b, int c) {
        return Math.min(angle(x, y, c, a, b), Math.min(angle(x, y, a, b, c), angle(x, y, b, c, a)));
    }

    private static double angle(double[] x, double[] y, int p, int c, int q) {
        double ux = x[p] - x[c], uy = y[p] - y[c], vx = x[q] - x[c], vy = y[q] - y[c];
        return Math.abs(Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy));
    }
}
