package org.facefit.facespace;

import org.facefit.fit.KdTree;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * Closest points on a triangle mesh: the nearest vertex (k-d tree), then the exact closest point
 * (Ericson, Real-Time Collision Detection §5.1.5) on every triangle round it and round its
 * neighbours. Exact for points near the surface, which is how the RBF alignment uses it.
 */
public final class SurfaceProjector {
    private final Mesh mesh;
    private final MeshTopology topo;
    private final KdTree tree;

    public SurfaceProjector(Mesh mesh) {
        this.mesh = mesh;
        this.topo = MeshTopology.of(mesh);
        this.tree = new KdTree(mesh.positions());
    }

    /** The closest surface point to p[o..o+2] into out[q..q+2]; returns its distance. */
    public double project(double[] p, int o, double[] out, int q) {
        int v = tree.nearest(p[o], p[o + 1], p[o + 2], null);
        double best = Double.POSITIVE_INFINITY;
        double[] c = new double[3];
        int[] ring = topo.neighbors(v);
        for (int k = -1; k < ring.length; k++) {
            int u = k < 0 ? v : ring[k];
            for (int t : topo.vertexTriangles(u)) {
                double d = closestOnTriangle(p, o, t, c);
                if (d < best) {
                    best = d;
                    System.arraycopy(c, 0, out, q, 3);
                }
            }
        }
        if (best == Double.POSITIVE_INFINITY) {
            out[q] = mesh.x(v);
            out[q + 1] = mesh.y(v);
            out[q + 2] = mesh.z(v);
            double dx = p[o] - out[q], dy = p[o + 1] - out[q + 1], dz = p[o + 2] - out[q + 2];
            return Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        return Math.sqrt(best);
    }

    /** Squared distance from p to triangle t; the closest point into c. */
    private double closestOnTriangle(double[] p, int o, int t, double[] c) {
        double[] x = mesh.positions();
        int ia = 3 * mesh.vertex(t, 0), ib = 3 * mesh.vertex(t, 1), ic = 3 * mesh.vertex(t, 2);
        double[] ab = new double[3], ac = new double[3], ap = new double[3];
        for (int k = 0; k < 3; k++) {
            ab[k] = x[ib + k] - x[ia + k];
            ac[k] = x[ic + k] - x[ia + k];
            ap[k] = p[o + k] - x[ia + k];
        }
        double d1 = dot(ab, ap), d2 = dot(ac, ap);
        double s, w;
        if (d1 <= 0 && d2 <= 0) {
            s = 0; w = 0;
        } else {
            double[] bp = new double[3], cp = new double[3];
            for (int k = 0; k < 3; k++) {
                bp[k] = p[o + k] - x[ib + k];
                cp[k] = p[o + k] - x[ic + k];
            }
            double d3 = dot(ab, bp), d4 = dot(ac, bp), d5 = dot(ab, cp), d6 = dot(ac, cp);
            double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
            if (d3 >= 0 && d4 <= d3) {
                s = 1; w = 0;
            } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
                s = d1 / (d1 - d3); w = 0;
            } else if (d6 >= 0 && d5 <= d6) {
                s = 0; w = 1;
            } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
                s = 0; w = d2 / (d2 - d6);
            } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
                w = (d4 - d3) / ((d4 - d3) + (d5 - d6)); s = 1 - w;
            } else {
                double denom = va + vb + vc;
                if (denom == 0) return Double.POSITIVE_INFINITY;
                s = vb / denom; w = vc / denom;
            }
        }
        double d = 0;
        for (int k = 0; k < 3; k++) {
            c[k] = x[ia + k] + s * ab[k] + w * ac[k];
            double e = p[o + k] - c[k];
            d += e * e;
        }
        return d;
    }

    private static double dot(double[] a, double[] b) {
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }
}
