package org.facefit.mesh;

import java.util.Arrays;
import org.joml.Vector3dc;

/**
 * Ray casting and closest-point queries on a triangle mesh, accelerated by a bounding volume
 * hierarchy over the triangles: built once by {@link #precompute(Mesh)}, then queried many times.
 * For picking in the viewer and for placing scanner samples on the surface.
 *
 * <p>Calling order: 1. {@code precompute(mesh)}; 2. {@link #closestHit} / {@link #closestPoint} any
 * number of times; 3. after moving vertices (and {@link Mesh#markPositionsChanged()}), {@link #refit()}
 * recomputes the boxes bottom-up — exact results at any deformation, only slower queries when the
 * deformation is large; call {@code precompute} again then.
 *
 * <p>The tree is built by median splits on the longest axis of the triangle centroids, leaves of at
 * most {@link #LEAF_SIZE} triangles, nodes stored depth-first in flat arrays (left child = next node).
 * Ray–triangle tests are Möller and Trumbore (1997), two-sided; closest points on triangles follow
 * the Voronoi-region method (Ericson 2005, §5.1.5). Not thread-safe during {@code refit}; queries may
 * run concurrently otherwise.
 */
public final class RayMeshIntersector {
    /** Triangles per leaf at most. */
    public static final int LEAF_SIZE = 4;
    /** Determinant below which a ray counts as parallel to a triangle (relative to |e1||e2||d|). */
    private static final double PARALLEL_EPS = 1e-14;

    /**
     * A point on the surface: triangle id, barycentrics (u for corner 1, v for corner 2, 1 − u − v
     * for corner 0), distance from the query origin and the point itself.
     */
    public record Hit(int triangle, double u, double v, double distance, double x, double y, double z) {
        /** The barycentric weight of corner 0. */
        public double w() { return 1 - u - v; }
    }

    private final Mesh mesh;
    private final int[] order;
    private final double[] lo, hi;
    private final int[] first, count, right;
    private int nodes;
    private long fittedVersion;

    private RayMeshIntersector(Mesh mesh) {
        this.mesh = mesh;
        int nf = mesh.triangleCount();
        order = new int[nf];
        for (int i = 0; i < nf; i++) order[i] = i;
        int maxNodes = Math.max(1, 2 * ((nf + LEAF_SIZE - 1) / LEAF_SIZE) * 2);
        lo = new double[3 * maxNodes];
        hi = new double[3 * maxNodes];
        first = new int[maxNodes];
        count = new int[maxNodes];
        right = new int[maxNodes];
        double[] centroid = new double[3 * nf];
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        for (int t = 0; t < nf; t++) {
            for (int k = 0; k < 3; k++) {
                centroid[3 * t + k] = (x[3 * tri[3 * t] + k] + x[3 * tri[3 * t + 1] + k] + x[3 * tri[3 * t + 2] + k]) / 3;
            }
        }
        nodes = 0;
        if (nf > 0) build(0, nf, centroid);
        refitBoxes();
        fittedVersion = mesh.positionsVersion();
    }

    /** Builds the hierarchy over the mesh's triangles (O(F log F)). */
    public static RayMeshIntersector precompute(Mesh mesh) {
        return new RayMeshIntersector(mesh);
    }

    public Mesh mesh() { return mesh; }

    /** Whether the mesh's positions changed since the boxes were last fitted. */
    public boolean isStale() { return mesh.positionsVersion() != fittedVersion; }

    /** Number of tree nodes. */
    public int nodeCount() { return nodes; }

    private int build(int from, int to, double[] centroid) {
        int node = nodes++;
        if (to - from <= LEAF_SIZE) {
            first[node] = from;
            count[node] = to - from;
            return node;
        }
        double[] cl = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY};
        double[] ch = {Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (int i = from; i < to; i++) {
            for (int k = 0; k < 3; k++) {
                double c = centroid[3 * order[i] + k];
                if (c < cl[k]) cl[k] = c;
                if (c > ch[k]) ch[k] = c;
            }
        }
        int axis = 0;
        for (int k = 1; k < 3; k++) if (ch[k] - cl[k] > ch[axis] - cl[axis]) axis = k;
        int mid = (from + to) >>> 1;
        select(from, to - 1, mid, centroid, axis);
        count[node] = 0;
        build(from, mid, centroid);
        right[node] = build(mid, to, centroid);
        return node;
    }

    /** Quickselect: puts the k-th smallest centroid (on axis) at k, smaller ones before it. */
    private void select(int l, int r, int k, double[] centroid, int axis) {
        while (r > l) {
            int m = (l + r) >>> 1;
            double pivot = centroid[3 * order[m] + axis];
            int i = l, j = r;
            while (i <= j) {
                while (Double.compare(centroid[3 * order[i] + axis], pivot) < 0) i++;
                while (Double.compare(centroid[3 * order[j] + axis], pivot) > 0) j--;
                if (i <= j) {
                    int s = order[i]; order[i] = order[j]; order[j] = s;
                    i++;
                    j--;
                }
            }
            if (k <= j) r = j;
            else if (k >= i) l = i;
            else return;
        }
    }

    /**
     * Recomputes every box from the current positions, bottom-up (children come after their parent in
     * the depth-first layout). O(F).
     */
    public void refit() {
        refitBoxes();
        fittedVersion = mesh.positionsVersion();
    }

    private void refitBoxes() {
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        for (int n = nodes - 1; n >= 0; n--) {
            int o = 3 * n;
            if (count[n] > 0) {
                for (int k = 0; k < 3; k++) { lo[o + k] = Double.POSITIVE_INFINITY; hi[o + k] = Double.NEGATIVE_INFINITY; }
                for (int i = first[n]; i < first[n] + count[n]; i++) {
                    int t = order[i];
                    for (int c = 0; c < 3; c++) {
                        int p = 3 * tri[3 * t + c];
                        for (int k = 0; k < 3; k++) {
                            double v = x[p + k];
                            if (v < lo[o + k]) lo[o + k] = v;
                            if (v > hi[o + k]) hi[o + k] = v;
                        }
                    }
                }
            } else {
                int a = 3 * (n + 1), b = 3 * right[n];
                for (int k = 0; k < 3; k++) {
                    lo[o + k] = Math.min(lo[a + k], lo[b + k]);
                    hi[o + k] = Math.max(hi[a + k], hi[b + k]);
                }
            }
        }
    }

    public Hit closestHit(Vector3dc origin, Vector3dc direction) {
        return closestHit(origin.x(), origin.y(), origin.z(), direction.x(), direction.y(), direction.z());
    }

    /**
     * The nearest intersection of the ray origin + s·direction (s ≥ 0) with either side of a
     * triangle, or {@code null}. {@link Hit#distance()} is in the units of the positions (the
     * direction need not be normalized).
     */
    public Hit closestHit(double ox, double oy, double oz, double dx, double dy, double dz) {
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        if (!(len > 0) || nodes == 0) return null;
        dx /= len; dy /= len; dz /= len;
        double ix = 1 / dx, iy = 1 / dy, iz = 1 / dz;
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        double best = Double.POSITIVE_INFINITY, bu = 0, bv = 0;
        int bestT = -1;
        int[] stack = new int[128];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int n = stack[--sp];
            if (boxEntry(n, ox, oy, oz, ix, iy, iz, best) == Double.POSITIVE_INFINITY) continue;
            if (count[n] > 0) {
                for (int i = first[n]; i < first[n] + count[n]; i++) {
                    int t = order[i];
                    int a = 3 * tri[3 * t], b = 3 * tri[3 * t + 1], c = 3 * tri[3 * t + 2];
                    double e1x = x[b] - x[a], e1y = x[b + 1] - x[a + 1], e1z = x[b + 2] - x[a + 2];
                    double e2x = x[c] - x[a], e2y = x[c + 1] - x[a + 1], e2z = x[c + 2] - x[a + 2];
                    double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
                    double det = e1x * px + e1y * py + e1z * pz;
                    double scale = Math.sqrt((e1x * e1x + e1y * e1y + e1z * e1z) * (e2x * e2x + e2y * e2y + e2z * e2z));
                    if (!(Math.abs(det) > PARALLEL_EPS * scale)) continue;
                    double inv = 1 / det;
                    double sx = ox - x[a], sy = oy - x[a + 1], sz = oz - x[a + 2];
                    double u = (sx * px + sy * py + sz * pz) * inv;
                    if (u < 0 || u > 1) continue;
                    double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
                    double v = (dx * qx + dy * qy + dz * qz) * inv;
                    if (v < 0 || u + v > 1) continue;
                    double s = (e2x * qx + e2y * qy + e2z * qz) * inv;
                    if (s >= 0 && s < best) {
                        best = s;
                        bu = u;
                        bv = v;
                        bestT = t;
                    }
                }
            } else {
                int l = n + 1, r = right[n];
                double dl = boxEntry(l, ox, oy, oz, ix, iy, iz, best), dr = boxEntry(r, ox, oy, oz, ix, iy, iz, best);
                if (sp + 2 > stack.length) stack = Arrays.copyOf(stack, stack.length * 2);
                // Push the farther child first so the nearer one is searched first.
                if (dl <= dr) {
                    if (dr != Double.POSITIVE_INFINITY) stack[sp++] = r;
                    if (dl != Double.POSITIVE_INFINITY) stack[sp++] = l;
                } else {
                    if (dl != Double.POSITIVE_INFINITY) stack[sp++] = l;
                    if (dr != Double.POSITIVE_INFINITY) stack[sp++] = r;
                }
            }
        }
        if (bestT < 0) return null;
        return new Hit(bestT, bu, bv, best, ox + best * dx, oy + best * dy, oz + best * dz);
    }

    /** Slab test: the entry distance of the ray into node n's box, or +∞ if it misses or enters after maxT. */
    private double boxEntry(int n, double ox, double oy, double oz, double ix, double iy, double iz, double maxT) {
        int o = 3 * n;
        double t0 = 0, t1 = maxT;
        for (int k = 0; k < 3; k++) {
            double org = k == 0 ? ox : k == 1 ? oy : oz, inv = k == 0 ? ix : k == 1 ? iy : iz;
            double a = (lo[o + k] - org) * inv, b = (hi[o + k] - org) * inv;
            double near = Math.min(a, b), far = Math.max(a, b);
            // A NaN (origin on a slab plane, zero direction component) fails both tests: no bound.
            if (near > t0) t0 = near;
            if (far < t1) t1 = far;
        }
        return t0 <= t1 ? t0 : Double.POSITIVE_INFINITY;
    }

    public Hit closestPoint(Vector3dc point) {
        return closestPoint(point.x(), point.y(), point.z());
    }

    /** The point of the surface nearest to (px, py, pz), or {@code null} for a mesh without triangles. */
    public Hit closestPoint(double px, double py, double pz) {
        if (nodes == 0) return null;
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        double best = Double.POSITIVE_INFINITY;
        double[] r = new double[5], bestR = new double[5];
        int bestT = -1;
        int[] stack = new int[128];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            int n = stack[--sp];
            if (boxDistance2(n, px, py, pz) >= best) continue;
            if (count[n] > 0) {
                for (int i = first[n]; i < first[n] + count[n]; i++) {
                    int t = order[i];
                    closestOnTriangle(x, 3 * tri[3 * t], 3 * tri[3 * t + 1], 3 * tri[3 * t + 2], px, py, pz, r);
                    double ddx = r[2] - px, ddy = r[3] - py, ddz = r[4] - pz;
                    double d2 = ddx * ddx + ddy * ddy + ddz * ddz;
                    if (d2 < best) {
                        best = d2;
                        bestT = t;
                        System.arraycopy(r, 0, bestR, 0, 5);
                    }
                }
            } else {
                int l = n + 1, rr = right[n];
                double dl = boxDistance2(l, px, py, pz), dr = boxDistance2(rr, px, py, pz);
                if (sp + 2 > stack.length) stack = Arrays.copyOf(stack, stack.length * 2);
                if (dl <= dr) { stack[sp++] = rr; stack[sp++] = l; } else { stack[sp++] = l; stack[sp++] = rr; }
            }
        }
        if (bestT < 0) return null;
        return new Hit(bestT, bestR[0], bestR[1], Math.sqrt(best), bestR[2], bestR[3], bestR[4]);
    }

    private double boxDistance2(int n, double px, double py, double pz) {
        int o = 3 * n;
        double dx = Math.max(0, Math.max(lo[o] - px, px - hi[o]));
        double dy = Math.max(0, Math.max(lo[o + 1] - py, py - hi[o + 1]));
        double dz = Math.max(0, Math.max(lo[o + 2] - pz, pz - hi[o + 2]));
        return dx * dx + dy * dy + dz * dz;
    }

    /**
     * Closest point to p on triangle (a, b, c) (flat offsets into x): writes {u, v, qx, qy, qz} with
     * q = a + u (b − a) + v (c − a). Classifies p by the Voronoi regions of the vertices, edges and face.
     */
    static void closestOnTriangle(double[] x, int a, int b, int c, double px, double py, double pz, double[] out) {
        double abx = x[b] - x[a], aby = x[b + 1] - x[a + 1], abz = x[b + 2] - x[a + 2];
        double acx = x[c] - x[a], acy = x[c + 1] - x[a + 1], acz = x[c + 2] - x[a + 2];
        double apx = px - x[a], apy = py - x[a + 1], apz = pz - x[a + 2];
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        double u, v;
        if (d1 <= 0 && d2 <= 0) {
            u = 0; v = 0;
        } else {
            double bpx = px - x[b], bpy = py - x[b + 1], bpz = pz - x[b + 2];
            double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
            double cpx = px - x[c], cpy = py - x[c + 1], cpz = pz - x[c + 2];
            double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
            double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
            if (d3 >= 0 && d4 <= d3) {
                u = 1; v = 0;                                   // vertex b
            } else if (d6 >= 0 && d5 <= d6) {
                u = 0; v = 1;                                   // vertex c
            } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
                u = d1 / (d1 - d3); v = 0;                      // edge ab
            } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
                u = 0; v = d2 / (d2 - d6);                      // edge ac
            } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
                double w = (d4 - d3) / ((d4 - d3) + (d5 - d6)); // edge bc
                u = 1 - w; v = w;
            } else {
                double denom = va + vb + vc;                    // inside the face
                if (!(Math.abs(denom) > 0)) { u = 0; v = 0; } else { u = vb / denom; v = vc / denom; }
            }
        }
        out[0] = u;
        out[1] = v;
        out[2] = x[a] + u * abx + v * acx;
        out[3] = x[a + 1] + u * aby + v * acy;
        out[4] = x[a + 2] + u * abz + v * acz;
    }
}
