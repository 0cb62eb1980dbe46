package org.facefit.facespace;

import java.util.Arrays;
import java.util.PriorityQueue;
import org.facefit.mesh.MeshTopology;

/**
 * The widened, overlapping vertex set of a face region and its blend weights: the support of the
 * region's PCA space in the two-level hierarchy (the paper's §2 and Fig. 2) and the weights with
 * which a regional change is written back into the face (its §3.2 working-region mode replaces a
 * region by its projection F_r and does not say how F_r meets the rest of the face; this is
 * FaceFit's answer, in the manner of Blanz and Vetter's blended segments).
 * <p>
 * The rule: d(v) is the shortest path length along mesh edges (on the reference face) from vertex v
 * to the region's own (disjoint) vertices, so d = 0 on the region. The support is every vertex with
 * d &lt; {@code band}; its weight is the smoothstep w = s²(3 − 2s), s = 1 − d / band: 1 on the region
 * itself, falling with zero slope at both ends to 0 at distance {@code band}. Neighbouring regions'
 * supports therefore overlap by up to {@code band} on each side of their common border, and a
 * regional change fades out over {@code band} of surface however thin the region is.
 *
 * @param vertices the support, ascending (the region's vertices and the band round them)
 * @param weights  one weight in (0, 1] per support vertex, in the order of {@code vertices}
 * @param distance the edge-path distance d of each support vertex from the region, same order
 */
public record RegionSupport(int[] vertices, double[] weights, double[] distance) {
    /** The default band width: 6 cm of surface on the reference head (1 mesh unit = 100 mm). */
    public static final double DEFAULT_BAND = 0.6;
    /**
     * The forehead's band: its modes lift and lengthen the crown by up to 3 cm at 3 SD (the region
     * reaches onto the scalp, where the forehead targets move the skull), which a 6 cm fade turns
     * into a ridge at the back of the head; 12 cm carries the change over the crown.
     */
    public static final double FOREHEAD_BAND = 1.2;

    /** The band width used for a region of the reference face. */
    public static double band(FaceRegion r) {
        return r == FaceRegion.FOREHEAD ? FOREHEAD_BAND : DEFAULT_BAND;
    }

    /**
     * @param topology  the reference mesh's topology
     * @param positions the reference face's flat positions (edge lengths)
     * @param region    the region's own vertices
     * @param band      the band width in mesh units, positive
     */
    public static RegionSupport of(MeshTopology topology, double[] positions, int[] region, double band) {
        if (!(band > 0)) throw new IllegalArgumentException("band must be positive, got " + band);
        int n = topology.vertexCount();
        double[] d = new double[n];
        Arrays.fill(d, Double.POSITIVE_INFINITY);
        PriorityQueue<double[]> queue = new PriorityQueue<>((a, b) -> Double.compare(a[0], b[0]));
        for (int v : region) {
            d[v] = 0;
            queue.add(new double[] {0, v});
        }
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int v = (int) top[1];
            if (top[0] > d[v]) continue;
            for (int k = 0; k < topology.degree(v); k++) {
                int u = topology.neighbor(v, k);
                double du = d[v] + length(positions, v, u);
                if (du < d[u] && du < band) {
                    d[u] = du;
                    queue.add(new double[] {du, u});
                }
            }
        }
        int count = 0;
        for (int v = 0; v < n; v++) if (d[v] < band) count++;
        int[] vs = new int[count];
        double[] w = new double[count], dist = new double[count];
        for (int v = 0, i = 0; v < n; v++) {
            if (!(d[v] < band)) continue;
            vs[i] = v;
            dist[i] = d[v];
            w[i] = weight(d[v], band);
            i++;
        }
        return new RegionSupport(vs, w, dist);
    }

    /** The smoothstep fall-off: 1 at d = 0, 0 from d = band on, zero slope at both ends. */
    public static double weight(double d, double band) {
        if (d <= 0) return 1;
        if (d >= band) return 0;
        double s = 1 - d / band;
        return s * s * (3 - 2 * s);
    }

    private static double length(double[] p, int a, int b) {
        double x = p[3 * a] - p[3 * b], y = p[3 * a + 1] - p[3 * b + 1], z = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(x * x + y * y + z * z);
    }

    /** Copies of the arrays. */
    @Override
    public int[] vertices() { return vertices.clone(); }

    @Override
    public double[] weights() { return weights.clone(); }

    @Override
    public double[] distance() { return distance.clone(); }
}
