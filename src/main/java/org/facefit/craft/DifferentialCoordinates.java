package org.facefit.craft;

import org.facefit.mesh.MeshTopology;

/**
 * The β_i of Eq. 2: the previous differential coordinates, rotated and rescaled so that a pull
 * bends the surface instead of shearing it (FiberMesh, Nealen et al. 2007, §5, after Sorkine et al.
 * 2004).
 *
 * <p>At the start of a drag each ROI vertex keeps its umbrella Laplacian δ⁰_i = v_i − mean of its
 * neighbours, its area-weighted normal n⁰_i and the mean length e⁰_i of its ring edges. For a
 * current surface estimate (the previous drag step's result) β_i = (e_i / e⁰_i) · R(n⁰_i → n_i) δ⁰_i:
 * R the smallest rotation taking the rest normal to the current one (Rodrigues' formula), so the
 * normal part of δ (FiberMesh's curvature c_i·n_i) follows the rotated surface, and the ring's
 * length ratio rescales it with the local stretch. At zero pull n_i = n⁰_i and e_i = e⁰_i, so
 * β = δ⁰ and the solve gives back the face unchanged. FiberMesh alternates between estimating the
 * rotations and solving for the positions; a drag does one alternation per step, each step's
 * rotations taken from the step before.
 */
public final class DifferentialCoordinates {
    private final MeshTopology topo;
    private final int[] rows;
    private final int[] tri;
    private final double[] delta, normal, edge;

    /** Records δ⁰, n⁰ and e⁰ of the {@code rows} vertices on the face {@code positions}. */
    public DifferentialCoordinates(MeshTopology topo, int[] triangles, int[] rows, double[] positions) {
        this.topo = topo;
        this.rows = rows.clone();
        this.tri = triangles;
        delta = new double[3 * rows.length];
        normal = new double[3 * rows.length];
        edge = new double[rows.length];
        double[] n = new double[3];
        for (int r = 0; r < rows.length; r++) {
            int v = rows[r];
            int deg = topo.degree(v);
            double sx = 0, sy = 0, sz = 0;
            for (int j = 0; j < deg; j++) {
                int u = topo.neighbor(v, j);
                sx += positions[3 * u];
                sy += positions[3 * u + 1];
                sz += positions[3 * u + 2];
            }
            delta[3 * r] = positions[3 * v] - sx / deg;
            delta[3 * r + 1] = positions[3 * v + 1] - sy / deg;
            delta[3 * r + 2] = positions[3 * v + 2] - sz / deg;
            normalAt(v, positions, n);
            System.arraycopy(n, 0, normal, 3 * r, 3);
            edge[r] = ringEdge(v, positions);
        }
    }

    /** The rest differential coordinates δ⁰ (row order, x y z; a copy). */
    public double[] rest() { return delta.clone(); }

    /** Writes β for the current estimate {@code positions} into {@code beta} (row order, x y z). */
    public void beta(double[] positions, double[] beta) {
        double[] n = new double[3];
        for (int r = 0; r < rows.length; r++) {
            int v = rows[r];
            normalAt(v, positions, n);
            double ax = normal[3 * r], ay = normal[3 * r + 1], az = normal[3 * r + 2];
            double dx = delta[3 * r], dy = delta[3 * r + 1], dz = delta[3 * r + 2];
            double e = edge[r] > 0 ? ringEdge(v, positions) / edge[r] : 1;
            // Rodrigues: axis k = a × b, sin = |k|, cos = a·b
            double kx = ay * n[2] - az * n[1], ky = az * n[0] - ax * n[2], kz = ax * n[1] - ay * n[0];
            double cos = ax * n[0] + ay * n[1] + az * n[2];
            double sin = Math.sqrt(kx * kx + ky * ky + kz * kz);
            if (sin > 1e-12 && cos > -0.999) {
                kx /= sin;
                ky /= sin;
                kz /= sin;
                double kd = kx * dx + ky * dy + kz * dz;
                double cx = ky * dz - kz * dy, cy = kz * dx - kx * dz, cz = kx * dy - ky * dx;
                double rx = dx * cos + cx * sin + kx * kd * (1 - cos);
                double ry = dy * cos + cy * sin + ky * kd * (1 - cos);
                double rz = dz * cos + cz * sin + kz * kd * (1 - cos);
                dx = rx;
                dy = ry;
                dz = rz;
            }
            beta[3 * r] = e * dx;
            beta[3 * r + 1] = e * dy;
            beta[3 * r + 2] = e * dz;
        }
    }

    /** The unit area-weighted normal at v (zero when v has no triangle). */
    private void normalAt(int v, double[] p, double[] out) {
        double nx = 0, ny = 0, nz = 0;
        for (int k = 0; k < topo.vertexTriangleCount(v); k++) {
            int t = topo.vertexTriangle(v, k);
            int a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
            double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
            double wx = p[3 * c] - p[3 * a], wy = p[3 * c + 1] - p[3 * a + 1], wz = p[3 * c + 2] - p[3 * a + 2];
            nx += uy * wz - uz * wy;
            ny += uz * wx - ux * wz;
            nz += ux * wy - uy * wx;
        }
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (len > 0) {
            nx /= len;
            ny /= len;
            nz /= len;
        }
        out[0] = nx;
        out[1] = ny;
        out[2] = nz;
    }

    private double ringEdge(int v, double[] p) {
        int deg = topo.degree(v);
        if (deg == 0) return 0;
        double s = 0;
        for (int j = 0; j < deg; j++) {
            int u = topo.neighbor(v, j);
            double dx = p[3 * u] - p[3 * v], dy = p[3 * u + 1] - p[3 * v + 1], dz = p[3 * u + 2] - p[3 * v + 2];
            s += Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        return s / deg;
    }
}
