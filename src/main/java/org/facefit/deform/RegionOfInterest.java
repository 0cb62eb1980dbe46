package org.facefit.deform;

import java.util.ArrayDeque;
import java.util.Arrays;
import java.util.PriorityQueue;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * The part of a mesh a template drag may move: the vertices near the seed (contour) vertices.
 *
 * <p>Made by {@link #rings} (within k edge rings of a seed), {@link #geodesic} (within a distance
 * along edges, Dijkstra) or {@link #euclidean} (within a straight-line distance of the nearest
 * seed, grown through edges so that it stays connected to the seeds).
 *
 * <p>Its {@link #fixed()} ring is every region vertex, seed or not, with a neighbour outside the
 * region: the deformation keeps those in place, so the region joins the rest of the mesh
 * continuously. {@link #interior()} is the rest (seeds included unless on the fixed ring).
 * All arrays are sorted vertex ids.
 */
public final class RegionOfInterest {
    private final int vertexCount;
    private final int[] vertices, seeds, fixed, interior;
    private final boolean[] member;

    private RegionOfInterest(MeshTopology topo, int[] seeds, boolean[] member) {
        this.vertexCount = topo.vertexCount();
        this.member = member;
        this.seeds = sortedUnique(seeds);
        int n = 0;
        for (boolean b : member) if (b) n++;
        vertices = new int[n];
        int k = 0;
        for (int v = 0; v < member.length; v++) if (member[v]) vertices[k++] = v;
        int[] fx = new int[n], in = new int[n];
        int nf = 0, ni = 0;
        for (int v : vertices) {
            boolean onRing = false;
            for (int j = 0; j < topo.degree(v) && !onRing; j++) onRing = !member[topo.neighbor(v, j)];
            if (onRing) fx[nf++] = v; else in[ni++] = v;
        }
        fixed = Arrays.copyOf(fx, nf);
        interior = Arrays.copyOf(in, ni);
    }

    private static int[] sortedUnique(int[] a) {
        return Arrays.stream(a).distinct().sorted().toArray();
    }

    private static void checkSeeds(int[] seeds, int n) {
        if (seeds.length == 0) throw new IllegalArgumentException("region of interest needs at least one seed vertex");
        for (int s : seeds) if (s < 0 || s >= n) throw new IllegalArgumentException("seed vertex " + s
                + " is not one of the mesh's " + n + " vertices");
    }

    /** The seeds and every vertex within {@code k} ≥ 0 edge rings of one. */
    public static RegionOfInterest rings(MeshTopology topo, int[] seeds, int k) {
        if (k < 0) throw new IllegalArgumentException("ring count must be ≥ 0, got " + k);
        int n = topo.vertexCount();
        checkSeeds(seeds, n);
        int[] dist = new int[n];
        Arrays.fill(dist, -1);
        boolean[] member = new boolean[n];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int s : seeds) if (dist[s] < 0) { dist[s] = 0; member[s] = true; queue.add(s); }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            if (dist[v] == k) continue;
            for (int j = 0; j < topo.degree(v); j++) {
                int u = topo.neighbor(v, j);
                if (dist[u] < 0) { dist[u] = dist[v] + 1; member[u] = true; queue.add(u); }
            }
        }
        return new RegionOfInterest(topo, seeds, member);
    }

    /** The vertices whose shortest path along edges to a seed is at most {@code radius}. */
    public static RegionOfInterest geodesic(Mesh mesh, MeshTopology topo, int[] seeds, double radius) {
        int n = topo.vertexCount();
        checkSeeds(seeds, n);
        double[] p = mesh.positions();
        double[] dist = new double[n];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        PriorityQueue<double[]> pq = new PriorityQueue<>((a, b) -> Double.compare(a[0], b[0]));
        for (int s : seeds) { dist[s] = 0; pq.add(new double[] {0, s}); }
        boolean[] member = new boolean[n];
        while (!pq.isEmpty()) {
            double[] top = pq.poll();
            int v = (int) top[1];
            if (top[0] > dist[v]) continue;
            member[v] = true;
            for (int j = 0; j < topo.degree(v); j++) {
                int u = topo.neighbor(v, j);
                double dx = p[3 * u] - p[3 * v], dy = p[3 * u + 1] - p[3 * v + 1], dz = p[3 * u + 2] - p[3 * v + 2];
                double d = dist[v] + Math.sqrt(dx * dx + dy * dy + dz * dz);
                if (d <= radius && d < dist[u]) { dist[u] = d; pq.add(new double[] {d, u}); }
            }
        }
        return new RegionOfInterest(topo, seeds, member);
    }

    /**
     * The vertices within straight-line distance {@code radius} of the nearest seed that are reached
     * from a seed through such vertices.
     */
    public static RegionOfInterest euclidean(Mesh mesh, MeshTopology topo, int[] seeds, double radius) {
        int n = topo.vertexCount();
        checkSeeds(seeds, n);
        double[] p = mesh.positions();
        boolean[] member = new boolean[n];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int s : seeds) if (!member[s]) { member[s] = true; queue.add(s); }
        double r2 = radius * radius;
        while (!queue.isEmpty()) {
            int v = queue.poll();
            for (int j = 0; j < topo.degree(v); j++) {
                int u = topo.neighbor(v, j);
                if (member[u]) continue;
                double best = Double.POSITIVE_INFINITY;
                for (int s : seeds) {
                    double dx = p[3 * u] - p[3 * s], dy = p[3 * u + 1] - p[3 * s + 1], dz = p[3 * u + 2] - p[3 * s + 2];
                    best = Math.min(best, dx * dx + dy * dy + dz * dz);
                }
                if (best <= r2) { member[u] = true; queue.add(u); }
            }
        }
        return new RegionOfInterest(topo, seeds, member);
    }

    /** Vertex count of the mesh this region belongs to. */
    public int meshVertexCount() { return vertexCount; }
    /** All region vertices, sorted (a copy). */
    public int[] vertices() { return vertices.clone(); }
    /** The seed vertices, sorted, distinct (a copy). */
    public int[] seeds() { return seeds.clone(); }
    /** Region vertices with a neighbour outside the region: kept in place (a copy). */
    public int[] fixed() { return fixed.clone(); }
    /** Region vertices not on the fixed ring (a copy). */
    public int[] interior() { return interior.clone(); }
    public int size() { return vertices.length; }
    public boolean contains(int v) { return v >= 0 && v < member.length && member[v]; }

    @Override public String toString() {
        return "RegionOfInterest[" + vertices.length + " vertices, " + seeds.length + " seeds, " + fixed.length + " fixed]";
    }
}
