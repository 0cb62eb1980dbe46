package org.facefit.facespace;

import java.util.Arrays;
import org.facefit.mesh.MeshTopology;

/**
 * Per-vertex blend weights of a face region, so that a regional change of the two-level face space
 * (the paper's §2 and §3.2, Fig. 2: one PCA space per region under the global one) fades into the
 * rest of the face instead of leaving a step at the region's border. The paper's working-region
 * mode (§3.2) replaces region r by its rectified version F_r, its projection into r's PCA space, and
 * does not say how F_r meets the unchanged rest of the face; this fall-off is FaceFit's answer.
 * <p>
 * The rule: the region's <em>border ring</em> is its vertices with a mesh neighbour outside the
 * region; a vertex's ring number d is its edge-graph distance to the border ring, counted inside
 * the region (the border ring has d = 0). With R = min({@code rings}, D), D the largest ring number
 * of the vertex's connected part of the region, the weight is the smoothstep
 * w = t²(3 − 2t), t = min(1, d / R): 0 on the border ring, 1 from ring R inwards, with zero slope at
 * both ends. A part without a border ring (it covers a whole closed component) has weight 1.
 * Applied to the displacement of a regional reconstruction from the face being edited
 * ({@link PcaSpace#blend}), the change is exactly 0 on the border ring and outside the region and
 * grows smoothly to the full regional change in the interior. Regions only one or two rings deep
 * (on the reference head: cheeks, forehead, chin, face border) have no room for the fall-off and
 * still show a crease one or two edges in (docs/facespace.md gives the figures).
 */
public final class RegionWeights {
    /** The default width of the fall-off, in rings from the border ring. */
    public static final int DEFAULT_RINGS = 4;

    private RegionWeights() {
    }

    /**
     * @param topology the reference mesh's topology
     * @param region   the region's vertices (the order of the returned weights)
     * @param rings    the fall-off width R ≥ 1, in rings
     * @return one weight in [0, 1] per region vertex, in the region's order
     */
    public static double[] of(MeshTopology topology, int[] region, int rings) {
        if (rings < 1) throw new IllegalArgumentException("rings must be at least 1, got " + rings);
        int[] ring = ringNumbers(topology, region);
        int[] part = parts(topology, region);
        int parts = 0;
        for (int v : region) parts = Math.max(parts, part[v] + 1);
        int[] deepest = new int[parts];
        for (int v : region) deepest[part[v]] = Math.max(deepest[part[v]], ring[v]);
        double[] w = new double[region.length];
        for (int i = 0; i < region.length; i++) {
            int v = region[i];
            if (ring[v] == Integer.MAX_VALUE) {
                w[i] = 1;
                continue;
            }
            int r = Math.min(rings, deepest[part[v]]);
            w[i] = r == 0 ? 0 : smoothstep(Math.min(1.0, ring[v] / (double) r));
        }
        return w;
    }

    /** t²(3 − 2t) for t in [0, 1]. */
    static double smoothstep(double t) {
        return t * t * (3 - 2 * t);
    }

    /**
     * Ring numbers by breadth-first search inside the region from its border ring; indexed by mesh
     * vertex, −1 outside the region, {@link Integer#MAX_VALUE} where no border ring is reachable.
     */
    static int[] ringNumbers(MeshTopology topology, int[] region) {
        int n = topology.vertexCount();
        int[] ring = new int[n];
        Arrays.fill(ring, -1);
        for (int v : region) ring[v] = Integer.MAX_VALUE;
        int[] queue = new int[region.length];
        int head = 0, tail = 0;
        for (int v : region) {
            for (int k = 0; k < topology.degree(v); k++) {
                if (ring[topology.neighbor(v, k)] == -1) {
                    ring[v] = 0;
                    queue[tail++] = v;
                    break;
                }
            }
        }
        while (head < tail) {
            int v = queue[head++];
            for (int k = 0; k < topology.degree(v); k++) {
                int u = topology.neighbor(v, k);
                if (ring[u] == Integer.MAX_VALUE) {
                    ring[u] = ring[v] + 1;
                    queue[tail++] = u;
                }
            }
        }
        return ring;
    }

    /** Connected parts of the region (edges inside the region only), indexed by mesh vertex, −1 outside. */
    private static int[] parts(MeshTopology topology, int[] region) {
        int[] part = new int[topology.vertexCount()];
        Arrays.fill(part, -1);
        final int unseen = -2;
        for (int v : region) part[v] = unseen;
        int[] stack = new int[region.length];
        int count = 0;
        for (int s : region) {
            if (part[s] != unseen) continue;
            int top = 0;
            stack[top++] = s;
            part[s] = count;
            while (top > 0) {
                int v = stack[--top];
                for (int k = 0; k < topology.degree(v); k++) {
                    int u = topology.neighbor(v, k);
                    if (part[u] == unseen) {
                        part[u] = count;
                        stack[top++] = u;
                    }
                }
            }
            count++;
        }
        return part;
    }
}
