package org.facefit.teach;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.MeanValueWeights;
import org.facefit.param.MeshRegion;

/**
 * The mapping lesson's explanations of the chosen vertex, recomputed from the formulas independently of
 * the library: its one-ring angles and mean value weights (Floater 2003, Eq. 5.1) and its mean value
 * coordinates with respect to the flattened polygons applied to the texture polygon (Hormann–Floater 2006).
 */
final class ChosenVertex {
    private ChosenVertex() {
    }

    /**
     * The mean value weights of interior vertex v over the region's triangles, its ring in fan order,
     * with the 3D angles (Floater 2003, Eq. 5.1).
     */
    static TeachData.VertexWeights weightsOf(double[] pos, MeshRegion region, int v) {
        int[] tris = region.triangles();
        List<int[]> fan = new ArrayList<>();
        for (int f = 0; f < tris.length / 3; f++) {
            for (int c = 0; c < 3; c++) {
                if (tris[3 * f + c] == v) fan.add(new int[] {tris[3 * f + (c + 1) % 3], tris[3 * f + (c + 2) % 3]});
            }
        }
        if (fan.isEmpty()) throw new IllegalArgumentException("vertex " + v + " is not in the region");
        // order the fan: next triangle starts where this one ends
        int[] ring = new int[fan.size()];
        int[] first = fan.remove(0);
        ring[0] = first[0];
        int cur = first[1];
        for (int j = 1; j < ring.length; j++) {
            ring[j] = cur;
            int found = -1;
            for (int q = 0; q < fan.size(); q++) if (fan.get(q)[0] == cur) { found = q; break; }
            if (found < 0) throw new IllegalArgumentException("vertex " + v + " is on a boundary (open fan)");
            cur = fan.remove(found)[1];
        }
        int n = ring.length;
        double[] ang = new double[n], len = new double[n], w = new double[n], lam = new double[n];
        for (int j = 0; j < n; j++) {
            len[j] = dist(pos, v, ring[j]);
            ang[j] = angle(pos, v, ring[j], ring[(j + 1) % n]);
        }
        double sum = 0;
        for (int j = 0; j < n; j++) {
            w[j] = (Math.tan(ang[(j + n - 1) % n] / 2) + Math.tan(ang[j] / 2)) / len[j];
            sum += w[j];
        }
        for (int j = 0; j < n; j++) lam[j] = w[j] / sum;
        // cross-check with the library's weights (same formula, independent code)
        MeanValueWeights mv = new MeanValueWeights(pos, tris, region.meshVertexCount(), new int[] {v});
        int r = mv.rowOf(v);
        for (int q = mv.rowStart(r); q < mv.rowStart(r + 1); q++) {
            int j = indexOf(ring, mv.neighbor(q));
            if (j < 0 || Math.abs(mv.lambda(r, q) - lam[j]) > 1e-9) {
                throw new IllegalStateException("mean value weights of vertex " + v + " disagree with param.MeanValueWeights");
            }
        }
        return new TeachData.VertexWeights(v, ring, ang, len, w, lam);
    }

    /**
     * Mean value coordinates (Hormann–Floater 2006) of the flattened vertex w.r.t. the flattened loops,
     * applied to the texture polygon.
     */
    static TeachData.Transfer transferOf(int v, double[] flat, List<int[]> loops, double[] texPolygon) {
        int total = 0;
        int[] starts = new int[loops.size() + 1];
        for (int l = 0; l < loops.size(); l++) { starts[l] = total; total += loops.get(l).length; }
        starts[loops.size()] = total;
        double[] fp = new double[2 * total];
        for (int l = 0; l < loops.size(); l++) {
            int[] loop = loops.get(l);
            for (int k = 0; k < loop.length; k++) {
                fp[2 * (starts[l] + k)] = flat[2 * loop[k]];
                fp[2 * (starts[l] + k) + 1] = flat[2 * loop[k] + 1];
            }
        }
        double x = flat[2 * v], y = flat[2 * v + 1];
        // orientation: outer loop (largest |area|) counter-clockwise, holes clockwise; the weights'
        // signs follow the orientation, so flip the signed half-angle tangents of misoriented loops
        int outer = 0;
        double outerArea = -1;
        double[] area = new double[loops.size()];
        for (int l = 0; l < loops.size(); l++) {
            area[l] = BoundaryMapping.signedArea(Arrays.copyOfRange(fp, 2 * starts[l], 2 * starts[l + 1]));
            if (Math.abs(area[l]) > outerArea) { outerArea = Math.abs(area[l]); outer = l; }
        }
        double[] mu = new double[total];
        double sum = 0;
        for (int l = 0; l < loops.size(); l++) {
            double sign = ((l == outer) == (area[l] > 0)) ? 1 : -1;
            int n = starts[l + 1] - starts[l], b = starts[l];
            for (int k = 0; k < n; k++) {
                int prev = b + (k + n - 1) % n, at = b + k, next = b + (k + 1) % n;
                double r = Math.hypot(fp[2 * at] - x, fp[2 * at + 1] - y);
                double wk = sign * (halfTan(fp, prev, at, x, y) + halfTan(fp, at, next, x, y)) / r;
                mu[at] = wk;
                sum += wk;
            }
        }
        double u = 0, vv = 0;
        for (int p = 0; p < total; p++) {
            mu[p] /= sum;
            u += mu[p] * texPolygon[2 * p];
            vv += mu[p] * texPolygon[2 * p + 1];
        }
        int[] ids = new int[total];
        for (int l = 0; l < loops.size(); l++) System.arraycopy(loops.get(l), 0, ids, starts[l], loops.get(l).length);
        return new TeachData.Transfer(v, new double[] {x, y}, fp, texPolygon.clone(), ids, starts, mu, new double[] {u, vv});
    }

    /** tan(α/2) of the signed angle at (x, y) from polygon vertex i to j. */
    private static double halfTan(double[] p, int i, int j, double x, double y) {
        double ax = p[2 * i] - x, ay = p[2 * i + 1] - y, bx = p[2 * j] - x, by = p[2 * j + 1] - y;
        return (ax * by - ay * bx) / (Math.hypot(ax, ay) * Math.hypot(bx, by) + ax * bx + ay * by);
    }

    private static int indexOf(int[] a, int x) {
        for (int i = 0; i < a.length; i++) if (a[i] == x) return i;
        return -1;
    }

    /** The 3D distance between vertices a and b of #V by 3 positions p. */
    static double dist(double[] p, int a, int b) {
        return Math.sqrt(sq(p[3 * a] - p[3 * b]) + sq(p[3 * a + 1] - p[3 * b + 1]) + sq(p[3 * a + 2] - p[3 * b + 2]));
    }

    private static double angle(double[] p, int o, int a, int b) {
        double ax = p[3 * a] - p[3 * o], ay = p[3 * a + 1] - p[3 * o + 1], az = p[3 * a + 2] - p[3 * o + 2];
        double bx = p[3 * b] - p[3 * o], by = p[3 * b + 1] - p[3 * o + 1], bz = p[3 * b + 2] - p[3 * o + 2];
        double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
    }

    private static double sq(double x) { return x * x; }
}
