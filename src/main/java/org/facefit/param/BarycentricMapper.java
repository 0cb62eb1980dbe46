package org.facefit.param;

import java.util.Arrays;
import java.util.List;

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

    private BarycentricMapper(int meshVertices, int[] vertices, int controls, double[] m) {
        this.meshVertices = meshVertices;
        this.vertices = vertices;
        this.controls = controls;
        this.m = m;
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
    public static BarycentricMapper precompute(double[] flatUV, MeshRegion region, List<int[]> polygons, ContourInterpolation interpolation) {
        return precompute(flatUV, polygons, interpolation, region.vertices(), region.meshVertexCount(), region.vertices());
    }

    /** M for the rows of {@code rowVertices} (sorted, a subset of the sorted {@code regionVertices}). */
    private static BarycentricMapper precompute(double[] flatUV, List<int[]> polygons, ContourInterpolation interpolation,
                                                int[] regionVertices, int nv, int[] rowVertices) {
        int total = 0;
        for (int[] p : polygons) total += p.length;
        if (total != interpolation.polygonVertexCount()) throw new IllegalArgumentException(total + " polygon vertices but the interpolation has " + interpolation.polygonVertexCount());
        int[] verts = rowVertices;
        int c = interpolation.controlCount();
        // polygon positions in the flat domain, loops oriented so the domain lies to their left:
        // the outer one (largest area) counter-clockwise, the holes clockwise
        double[][] poly = new double[polygons.size()][];
        int[][] polyRow = new int[polygons.size()][];
        int[] polygonRowOf = new int[nv];
        Arrays.fill(polygonRowOf, -1);
        int base = 0, outer = 0;
        double outerArea = -1;
        for (int l = 0; l < polygons.size(); l++) {
            int[] loop = polygons.get(l);
            poly[l] = new double[2 * loop.length];
            polyRow[l] = new int[loop.length];
            for (int k = 0; k < loop.length; k++) {
                if (Arrays.binarySearch(regionVertices, loop[k]) < 0) throw new IllegalArgumentException("polygon vertex " + loop[k] + " is not in the region");
                poly[l][2 * k] = flatUV[2 * loop[k]];
                poly[l][2 * k + 1] = flatUV[2 * loop[k] + 1];
                polyRow[l][k] = base + k;
                polygonRowOf[loop[k]] = base + k;
            }
            base += loop.length;
            double area = Math.abs(BoundaryMapping.signedArea(poly[l]));
            if (area > outerArea) { outerArea = area; outer = l; }
        }
        for (int l = 0; l < poly.length; l++) {
            double area = BoundaryMapping.signedArea(poly[l]);
            if ((l == outer) != (area > 0)) { reverse(poly[l]); reverseInts(polyRow[l]); }
        }
        double[] m = new double[verts.length * c];
        double[] w = new double[total];
        int nRows = verts.length;
        for (int r = 0; r < nRows; r++) {
            int v = verts[r];
            int pr = polygonRowOf[v];
            if (pr >= 0) {
                m[interpolation.ctrlA(pr) * nRows + r] += 1 - interpolation.weightB(pr);
                m[interpolation.ctrlB(pr) * nRows + r] += interpolation.weightB(pr);
                continue;
            }
            double x = flatUV[2 * v], y = flatUV[2 * v + 1];
            double sum = 0;
            for (int l = 0; l < poly.length; l++) sum += meanValue(poly[l], x, y, polyRow[l], w);
            for (int p = 0; p < total; p++) {
                double lam = w[p] / sum;
                m[interpolation.ctrlA(p) * nRows + r] += lam * (1 - interpolation.weightB(p));
                m[interpolation.ctrlB(p) * nRows + r] += lam * interpolation.weightB(p);
            }
        }
        return new BarycentricMapper(nv, verts, c, m);
    }

    /**
     * Unnormalised mean value weights of point (x, y) for one closed polygon (Hormann–Floater 2006):
     * {@code w_i = (tan(α_{i−1}/2) + tan(α_i/2)) / r_i} with signed angles α_i at (x, y) of edge
     * i→i+1, {@code tan(α/2) = 2A / (r_i r_{i+1} + s_i·s_{i+1})}. Writes w at rows[k], returns Σ w.
     */
    static double meanValue(double[] poly, double x, double y, int[] rows, double[] w) {
        int n = poly.length / 2;
        double sum = 0;
        double prevTan = halfTan(poly, n - 1, 0, x, y);
        for (int k = 0; k < n; k++) {
            double t = halfTan(poly, k, (k + 1) % n, x, y);
            double dx = poly[2 * k] - x, dy = poly[2 * k + 1] - y;
            double r = Math.sqrt(dx * dx + dy * dy); // not Math.hypot: 5x slower, and no overflow at UV scale
            double wk = (prevTan + t) / r;
            w[rows[k]] = wk;
            sum += wk;
            prevTan = t;
        }
        return sum;
    }

    private static double halfTan(double[] poly, int i, int j, double x, double y) {
        double ax = poly[2 * i] - x, ay = poly[2 * i + 1] - y, bx = poly[2 * j] - x, by = poly[2 * j + 1] - y;
        double cross = ax * by - ay * bx;
        double dot = ax * bx + ay * by;
        return cross / (Math.sqrt((ax * ax + ay * ay) * (bx * bx + by * by)) + dot);
    }

    private static void reverse(double[] p) {
        int n = p.length / 2;
        for (int i = 0, j = n - 1; i < j; i++, j--) {
            double x = p[2 * i], y = p[2 * i + 1];
            p[2 * i] = p[2 * j]; p[2 * i + 1] = p[2 * j + 1];
            p[2 * j] = x; p[2 * j + 1] = y;
        }
    }

    private static void reverseInts(int[] a) {
        for (int i = 0, j = a.length - 1; i < j; i++, j--) { int t = a[i]; a[i] = a[j]; a[j] = t; }
    }

    /** Writes the UVs of the region's vertices (#V by 2 {@code uv}) from #controls by 2 texture points: UV = M · T. */
    public void map(double[] controlPoints, double[] uv) {
        if (controlPoints.length != 2 * controls) throw new IllegalArgumentException("expected " + 2 * controls + " control coordinates, got " + controlPoints.length);
        if (uv.length != 2 * meshVertices) throw new IllegalArgumentException("expected " + 2 * meshVertices + " uv coordinates, got " + uv.length);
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
     * Recomputes the rows of M of the given region vertices for a new flattening and interpolation
     * (same region, polygons and controls as at {@link #precompute}); other rows are kept. For
     * interactive drags where only part of the flattening moved; {@link #precompute} again for the
     * exact map. Call {@link #map} afterwards.
     */
    public void updateRows(double[] flatUV, List<int[]> polygons, ContourInterpolation interpolation, int[] rowVertices) {
        if (interpolation.controlCount() != controls) throw new IllegalArgumentException(interpolation.controlCount() + " controls, precomputed with " + controls);
        BarycentricMapper fresh = precompute(flatUV, polygons, interpolation, vertices, meshVertices, rowVertices);
        int n = vertices.length, nr = fresh.vertices.length;
        for (int i = 0; i < nr; i++) {
            int r = Arrays.binarySearch(vertices, fresh.vertices[i]);
            if (r < 0) throw new IllegalArgumentException("vertex " + fresh.vertices[i] + " is not in the region");
            for (int k = 0; k < controls; k++) m[k * n + r] = fresh.m[k * nr + i];
        }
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
