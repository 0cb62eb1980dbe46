package org.facefit.render;

import java.util.Arrays;

/**
 * How {@link SurfaceClusters} splits a surface: breadth-first patches over shared edges, grown from seeds
 * taken along a Morton curve of the triangle centroids, adding neighbours whose normal stays close to the
 * seed's (compact patches with narrow normal cones). Pure arithmetic; no GL.
 */
final class ClusterGrowth {
    private ClusterGrowth() {
    }

    /**
     * Grows the clusters over the mesh: seeds in Morton order of the triangle centroids, each cluster a
     * breadth-first patch of edge neighbours whose normals lie within {@link SurfaceClusters#GROW_ANGLE_COS} of the
     * seed's, up to {@link SurfaceClusters#TRIANGLES_PER_CLUSTER}. Returns the triangle order; {@code cuts[c]} receives
     * the first position of cluster c and {@code cuts[f]} the number of clusters.
     */
    static int[] grow(int[] ix, float[] p, int[] meshVertexOf, int f, int[] cuts) {
        float[] nrm = new float[3 * f];
        for (int t = 0; t < f; t++) unitNormal(ix, p, t, nrm);
        int[] adj = adjacency(ix, meshVertexOf, f);
        int[] seeds = mortonOrder(ix, p, f);
        boolean[] taken = new boolean[f];
        int[] order = new int[f];
        int[] queue = new int[f];
        int placed = 0, clusters = 0;
        for (int seed : seeds) {
            if (taken[seed]) continue;
            cuts[clusters++] = placed;
            int head = 0, tail = 0, size = 0;
            queue[tail++] = seed;
            taken[seed] = true;
            float sx = nrm[3 * seed], sy = nrm[3 * seed + 1], sz = nrm[3 * seed + 2];
            while (head < tail && size < SurfaceClusters.TRIANGLES_PER_CLUSTER) {
                int t = queue[head++];
                order[placed++] = t;
                size++;
                for (int k = 0; k < 3; k++) {
                    int u = adj[3 * t + k];
                    if (u < 0 || taken[u] || tail - head + size >= SurfaceClusters.TRIANGLES_PER_CLUSTER) continue;
                    if (nrm[3 * u] * sx + nrm[3 * u + 1] * sy + nrm[3 * u + 2] * sz < SurfaceClusters.GROW_ANGLE_COS) continue;
                    taken[u] = true;
                    queue[tail++] = u;
                }
            }
            // Queued but not placed (cluster full): give back.
            for (int k = head; k < tail; k++) taken[queue[k]] = false;
        }
        cuts[f] = clusters;
        return order;
    }

    /** Neighbour of triangle t across its edge k (corners k, k + 1), or −1; edges shared by more than two triangles count as open. */
    private static int[] adjacency(int[] ix, int[] meshVertexOf, int f) {
        EdgeTable firstUse = new EdgeTable(3 * f);
        int[] adj = new int[3 * f];
        Arrays.fill(adj, -1);
        for (int t = 0; t < f; t++) {
            for (int k = 0; k < 3; k++) {
                int a = ix[3 * t + k], b = ix[3 * t + (k + 1) % 3];
                if (meshVertexOf != null) { a = meshVertexOf[a]; b = meshVertexOf[b]; }
                long key = EdgeTable.key(a, b);
                int other = firstUse.get(key, -2);
                if (other == -2) {
                    firstUse.put(key, 3 * t + k);
                } else if (other >= 0) {
                    adj[3 * t + k] = other / 3;
                    adj[other] = t;
                    firstUse.put(key, -1);
                }
                // other == -1: a third triangle on the edge, left unconnected
            }
        }
        return adj;
    }

    private static void unitNormal(int[] ix, float[] p, int t, float[] out) {
        int a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double s = len > 1e-30 ? 1 / len : 0;
        out[3 * t] = (float) (nx * s);
        out[3 * t + 1] = (float) (ny * s);
        out[3 * t + 2] = (float) (nz * s);
    }

    /** Triangles along a Morton curve of their centroids (10 bits per axis over the bounding box). */
    private static int[] mortonOrder(int[] ix, float[] p, int f) {
        float lx = Float.MAX_VALUE, ly = lx, lz = lx, hx = -lx, hy = -lx, hz = -lx;
        for (int v = 0; v < p.length / 3; v++) {
            lx = Math.min(lx, p[3 * v]); hx = Math.max(hx, p[3 * v]);
            ly = Math.min(ly, p[3 * v + 1]); hy = Math.max(hy, p[3 * v + 1]);
            lz = Math.min(lz, p[3 * v + 2]); hz = Math.max(hz, p[3 * v + 2]);
        }
        float sx = 1023f / Math.max(1e-30f, hx - lx), sy = 1023f / Math.max(1e-30f, hy - ly), sz = 1023f / Math.max(1e-30f, hz - lz);
        long[] keys = new long[f];
        for (int t = 0; t < f; t++) {
            int a = 3 * ix[3 * t], b = 3 * ix[3 * t + 1], c = 3 * ix[3 * t + 2];
            float cx = (p[a] + p[b] + p[c]) / 3, cy = (p[a + 1] + p[b + 1] + p[c + 1]) / 3, cz = (p[a + 2] + p[b + 2] + p[c + 2]) / 3;
            keys[t] = morton((int) ((cx - lx) * sx), (int) ((cy - ly) * sy), (int) ((cz - lz) * sz)) << 31 | t;   // 30 + 31 bits
        }
        Arrays.sort(keys);
        int[] order = new int[f];
        for (int k = 0; k < f; k++) order[k] = (int) (keys[k] & 0x7FFFFFFFL);
        return order;
    }

    /** 30-bit Morton code of three 10-bit coordinates. */
    static long morton(int x, int y, int z) {
        return spread(x) | spread(y) << 1 | spread(z) << 2;
    }

    private static long spread(int v) {
        long x = v & 0x3FF;
        x = (x | x << 16) & 0x30000FFL;
        x = (x | x << 8) & 0x300F00FL;
        x = (x | x << 4) & 0x30C30C3L;
        x = (x | x << 2) & 0x9249249L;
        return x;
    }
}
