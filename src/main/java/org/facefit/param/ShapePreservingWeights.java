package org.facefit.param;

import java.util.Arrays;

/**
 * Floater's shape-preserving weights (M. S. Floater, "Parametrization and smooth approximation of
 * surface triangulations", CAGD 14, 1997, §5–6) — the flattening weights of the FaceFit paper §4.3.
 *
 * <p>For an interior vertex i with the ordered neighbours {@code p_1 … p_d}:
 * <ol>
 * <li>local geodesic polar map: the one-ring is laid flat around {@code i ↦ 0}, each neighbour at
 *     its 3D distance {@code ‖p_k − p_i‖} and at the polar angle {@code φ_k = 2π/Θ · Σ_{m<k} θ_m},
 *     where {@code θ_m} is the 3D angle at i of triangle (i, p_m, p_{m+1}) and {@code Θ = Σ θ_m}
 *     (lengths kept, angles scaled to a full turn);</li>
 * <li>for every k the ray from {@code q_k} through 0 leaves the flat ring through an edge
 *     {@code [q_l, q_{l+1}]}; 0 has barycentric coordinates {@code μ_{k,k}, μ_{l,k}, μ_{l+1,k} ≥ 0}
 *     in the triangle {@code (q_k, q_l, q_{l+1})}, other {@code μ_{j,k} = 0};</li>
 * <li>{@code λ_ij = (1/d) Σ_k μ_{j,k}}: positive, summing to 1, and on a planar mesh (Θ = 2π, the
 *     polar map is a rotation) they reproduce the centre exactly, so linear functions are
 *     reproduced.</li>
 * </ol>
 * A vertex whose triangles do not close around it (a boundary vertex, a non-manifold one) gets the
 * {@link MeanValueWeights mean value weights} instead (Floater 1997 defines the weights for interior
 * vertices only; the flattening constrains the boundary anyway).
 *
 * <p>Rows may be recomputed from several threads at once (no shared scratch).
 */
public final class ShapePreservingWeights extends OneRingWeights {

    public ShapePreservingWeights(double[] positions, int[] triangles, int vertexCount, int[] rows) {
        super(triangles, vertexCount, rows);
        recomputeAll(positions);
    }

    @Override public WeightKind kind() { return WeightKind.SHAPE_PRESERVING; }

    @Override
    protected void computeRow(double[] p, int r) {
        int s = rowStart(r), e = rowStart(r + 1);
        Arrays.fill(weight, s, e, 0.0);
        int d = e - s;
        int nt = cornerStart(r + 1) - cornerStart(r);
        int[] ring = new int[d], from = new int[d];
        if (d != nt || d < 3 || !orderedRing(r, s, e, d, ring, from)) {
            addMeanValueRow(p, r, s, e);
            return;
        }
        int i = rowVertex(r);
        double xi = p[3 * i], yi = p[3 * i + 1], zi = p[3 * i + 2];
        double[] qx = new double[d], qy = new double[d];
        // 3D angles θ_k between consecutive neighbours and lengths
        double total = 0;
        for (int k = 0; k < d; k++) {
            int a = ring[k], b = ring[(k + 1) % d];
            double ax = p[3 * a] - xi, ay = p[3 * a + 1] - yi, az = p[3 * a + 2] - zi;
            double bx = p[3 * b] - xi, by = p[3 * b + 1] - yi, bz = p[3 * b + 2] - zi;
            double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
            double theta = Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + az * bz);
            qx[k] = theta; // angle, for now
            qy[k] = Math.sqrt(ax * ax + ay * ay + az * az);
            if (qy[k] == 0) throw new IllegalArgumentException("degenerate one-ring: repeated vertex position at " + i);
            total += theta;
        }
        if (!(total > 0)) throw new IllegalArgumentException("degenerate one-ring at vertex " + i + ": all triangles flat");
        // the geodesic polar map: lengths kept, angles scaled to 2π
        double phi = 0, scale = 2 * Math.PI / total;
        for (int k = 0; k < d; k++) {
            double theta = qx[k], len = qy[k];
            qx[k] = len * Math.cos(phi);
            qy[k] = len * Math.sin(phi);
            phi += scale * theta;
        }
        for (int k = 0; k < d; k++) {
            // the edge [q_l, q_{l+1}] opposite q_k whose triangle with q_k holds the origin (best conditioned)
            int bestL = -1;
            double bestMin = Double.NEGATIVE_INFINITY, bk = 0, bl = 0, bm = 0;
            for (int l = 0; l < d; l++) {
                int m = (l + 1) % d;
                if (l == k || m == k) continue;
                double den = cross(qx[l] - qx[k], qy[l] - qy[k], qx[m] - qx[k], qy[m] - qy[k]);
                if (den == 0) continue;
                double mk = cross(qx[l], qy[l], qx[m], qy[m]) / den;
                double ml = cross(qx[m], qy[m], qx[k], qy[k]) / den;
                double mm = 1 - mk - ml;
                double min = Math.min(mk, Math.min(ml, mm));
                if (min > bestMin) { bestMin = min; bestL = l; bk = mk; bl = ml; bm = mm; }
            }
            if (bestL < 0) throw new IllegalArgumentException("degenerate one-ring at vertex " + i);
            weight[from[k]] += bk / d;
            weight[from[bestL]] += bl / d;
            weight[from[(bestL + 1) % d]] += bm / d;
        }
    }

    private static double cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

    /**
     * Orders row r's neighbours around its vertex (each triangle (i, j, k) gives j → k): true and
     * {@code ring[0 … d)} with their entries {@code from[]} when they form one closed cycle.
     */
    private boolean orderedRing(int r, int s, int e, int d, int[] ring, int[] from) {
        int[] next = new int[d];
        Arrays.fill(next, -1);
        for (int q = cornerStart(r); q < cornerStart(r + 1); q++) {
            int corner = corner(q), t = corner / 3, c = corner % 3;
            int j = slot(s, e, triangles[3 * t + (c + 1) % 3]) - s, k = slot(s, e, triangles[3 * t + (c + 2) % 3]) - s;
            if (next[j] >= 0) return false; // two triangles leave j the same way: not a disc around i
            next[j] = k;
        }
        int at = 0;
        for (int n = 0; n < d; n++) {
            if (at < 0) return false;
            ring[n] = neighbor(s + at);
            from[n] = s + at;
            at = next[at];
            if (at == 0 && n < d - 1) return false; // a shorter cycle
        }
        return at == 0;
    }
}
