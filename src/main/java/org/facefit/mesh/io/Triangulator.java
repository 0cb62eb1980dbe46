package org.facefit.mesh.io;

/**
 * Splits a planar-ish polygon (3D corners) into n − 2 triangles that keep its orientation.
 *
 * <p>The polygon is projected onto its best-fit plane, whose normal is Newell's normal (the sum of
 * the edge cross products, robust for non-planar and concave polygons). A convex polygon is cut as a
 * fan; a concave one by ear clipping in that plane (an ear: a convex corner whose triangle contains no
 * other remaining corner). Self-intersecting or degenerate polygons, which have no valid ear at some
 * step, still get n − 2 triangles: the next corner is clipped anyway, so the output always covers
 * every corner and the call never loops.
 *
 * <p>Reuse one instance for many polygons: its work arrays grow as needed and are not reallocated.
 */
public final class Triangulator {
    private double[] px = new double[16], py = new double[16];
    private int[] prev = new int[16], next = new int[16];

    /**
     * Triangulates the polygon whose corners are vertices {@code poly[0..n)} of {@code positions}
     * (#V by 3). Writes 3 (n − 2) corner numbers (0..n−1, local to the polygon) into {@code out}.
     *
     * @return the number of triangles, n − 2
     */
    public int triangulate(double[] positions, int[] poly, int n, int[] out) {
        if (n < 3) throw new IllegalArgumentException("a polygon needs 3 corners, got " + n);
        if (n == 3) {
            out[0] = 0;
            out[1] = 1;
            out[2] = 2;
            return 1;
        }
        ensure(n);
        // Newell's normal
        double nx = 0, ny = 0, nz = 0, cx = 0, cy = 0, cz = 0;
        for (int i = 0; i < n; i++) {
            int a = 3 * poly[i], b = 3 * poly[(i + 1) % n];
            double ax = positions[a], ay = positions[a + 1], az = positions[a + 2];
            double bx = positions[b], by = positions[b + 1], bz = positions[b + 2];
            nx += (ay - by) * (az + bz);
            ny += (az - bz) * (ax + bx);
            nz += (ax - bx) * (ay + by);
            cx += ax;
            cy += ay;
            cz += az;
        }
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (!(len > 0)) return fan(n, out); // degenerate (collinear or zero area): any split will do
        nx /= len;
        ny /= len;
        nz /= len;
        // an in-plane basis (u, v) with u × v = normal, so the polygon is counter-clockwise in 2D
        double ux, uy, uz;
        if (Math.abs(nx) < 0.9) {
            ux = 0; uy = nz; uz = -ny;   // (1,0,0) × n
        } else {
            ux = -nz; uy = 0; uz = nx;   // (0,1,0) × n
        }
        double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
        ux /= ul;
        uy /= ul;
        uz /= ul;
        double vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
        cx /= n;
        cy /= n;
        cz /= n;
        double scale = 0;
        for (int i = 0; i < n; i++) {
            int a = 3 * poly[i];
            double dx = positions[a] - cx, dy = positions[a + 1] - cy, dz = positions[a + 2] - cz;
            px[i] = dx * ux + dy * uy + dz * uz;
            py[i] = dx * vx + dy * vy + dz * vz;
            scale = Math.max(scale, Math.abs(px[i]) + Math.abs(py[i]));
        }
        double eps = 1e-12 * scale * scale;
        if (isConvex(n, eps)) return fan(n, out);
        return clipEars(n, eps, out);
    }

    private void ensure(int n) {
        if (px.length < n) {
            int c = Math.max(n, 2 * px.length);
            px = new double[c];
            py = new double[c];
            prev = new int[c];
            next = new int[c];
        }
    }

    private static int fan(int n, int[] out) {
        for (int i = 1; i + 1 < n; i++) {
            out[3 * (i - 1)] = 0;
            out[3 * (i - 1) + 1] = i;
            out[3 * (i - 1) + 2] = i + 1;
        }
        return n - 2;
    }

    private double cross(int a, int b, int c) {
        return (px[b] - px[a]) * (py[c] - py[a]) - (py[b] - py[a]) * (px[c] - px[a]);
    }

    private boolean isConvex(int n, double eps) {
        for (int i = 0; i < n; i++) {
            if (cross((i + n - 1) % n, i, (i + 1) % n) < -eps) return false;
        }
        return true;
    }

    private int clipEars(int n, double eps, int[] out) {
        for (int i = 0; i < n; i++) {
            prev[i] = (i + n - 1) % n;
            next[i] = (i + 1) % n;
        }
        int remaining = n, t = 0, cur = 0, sinceLastEar = 0;
        while (remaining > 3) {
            int p = prev[cur], q = next[cur];
            boolean ear = cross(p, cur, q) > eps && noCornerInside(p, cur, q, eps);
            // after a full lap without an ear the polygon is self-intersecting or degenerate: clip anyway
            if (ear || sinceLastEar > remaining) {
                out[3 * t] = p;
                out[3 * t + 1] = cur;
                out[3 * t + 2] = q;
                t++;
                next[p] = q;
                prev[q] = p;
                remaining--;
                sinceLastEar = 0;
                cur = q;
            } else {
                sinceLastEar++;
                cur = q;
            }
        }
        out[3 * t] = prev[cur];
        out[3 * t + 1] = cur;
        out[3 * t + 2] = next[cur];
        return t + 1;
    }

    /** True if no remaining corner other than a, b, c lies inside or on triangle (a, b, c). */
    private boolean noCornerInside(int a, int b, int c, double eps) {
        for (int k = next[c]; k != a; k = next[k]) {
            if (px[k] == px[a] && py[k] == py[a] || px[k] == px[b] && py[k] == py[b] || px[k] == px[c] && py[k] == py[c]) {
                continue; // a repeated position (e.g. a bridge) does not block the ear
            }
            if (cross(a, b, k) >= -eps && cross(b, c, k) >= -eps && cross(c, a, k) >= -eps) return false;
        }
        return true;
    }
}
