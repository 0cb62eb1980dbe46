package org.facefit.correspond;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.PriorityQueue;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * A feature contour on the mesh surface: between consecutive feature points the contour follows
 * the shortest path on the edge graph (Dijkstra, Euclidean edge lengths on the current positions),
 * each end snapped to the nearest vertex of its surface point ({@link SurfacePoint#nearestVertex}).
 *
 * <p>The result is the ordered vertex chain, its cumulative 3D arc length, and where in the chain
 * each feature point sits. These arc lengths are what the paper's §4.3 interpolation of the texture
 * contour uses (see {@link TextureContour}).
 *
 * <p>Shapes: #C chain vertices; {@code arcLength} #C (+1 for a closed path: the last entry is the
 * length back to the start); {@code featureIndex} #P, increasing.
 */
public final class ContourPath {
    private final int[] vertices;
    private final double[] arcLength;
    private final int[] featureIndex;
    private final boolean closed;

    private ContourPath(int[] vertices, double[] arcLength, int[] featureIndex, boolean closed) {
        this.vertices = vertices;
        this.arcLength = arcLength;
        this.featureIndex = featureIndex;
        this.closed = closed;
    }

    /**
     * The contour through the feature points in order (closed: back to the first).
     *
     * @throws IllegalArgumentException if two consecutive feature points are not connected on the mesh
     */
    public static ContourPath through(Mesh mesh, MeshTopology topology, List<SurfacePoint> points, boolean closed) {
        if (points.size() < (closed ? 3 : 2)) throw new IllegalArgumentException("a contour needs at least "
                + (closed ? 3 : 2) + " points");
        int p = points.size();
        int[] snapped = new int[p];
        for (int i = 0; i < p; i++) snapped[i] = points.get(i).nearestVertex(mesh);
        List<Integer> chain = new ArrayList<>();
        int[] featureIndex = new int[p];
        int segments = closed ? p : p - 1;
        chain.add(snapped[0]);
        for (int s = 0; s < segments; s++) {
            featureIndex[s] = chain.size() - 1;
            int[] path = shortestPath(mesh, topology, snapped[s], snapped[(s + 1) % p]);
            for (int k = 1; k < path.length; k++) chain.add(path[k]);
        }
        if (closed) {
            chain.remove(chain.size() - 1); // the path's end is the start again
        } else {
            featureIndex[p - 1] = chain.size() - 1;
        }
        int[] v = chain.stream().mapToInt(Integer::intValue).toArray();
        int n = closed ? v.length + 1 : v.length;
        double[] s = new double[n];
        for (int k = 1; k < n; k++) s[k] = s[k - 1] + distance(mesh, v[k - 1], v[k % v.length]);
        return new ContourPath(v, s, featureIndex, closed);
    }

    /**
     * The mesh path of a feature contour: its correspondences' mesh points in contour order, so that
     * feature point j is the correspondence {@code contour.ids().get(j)}.
     */
    public static ContourPath of(Mesh mesh, MeshTopology topology, FeatureContour contour, Correspondences all) {
        List<SurfacePoint> pts = contour.resolve(all).stream().map(Correspondence::mesh).toList();
        return through(mesh, topology, pts, contour.closed());
    }

    /** Same as {@link #through} with feature points at the given vertices. */
    public static ContourPath throughVertices(Mesh mesh, MeshTopology topology, int[] featureVertices, boolean closed) {
        List<SurfacePoint> pts = Arrays.stream(featureVertices).mapToObj(SurfacePoint::ofVertex).toList();
        return through(mesh, topology, pts, closed);
    }

    /**
     * The shortest edge path from vertex {@code from} to vertex {@code to}, both included
     * (a single vertex when they are equal), by Dijkstra with Euclidean edge lengths.
     *
     * @throws IllegalArgumentException if {@code to} cannot be reached
     */
    public static int[] shortestPath(Mesh mesh, MeshTopology topology, int from, int to) {
        if (from == to) return new int[] {from};
        int n = topology.vertexCount();
        double[] dist = new double[n];
        int[] prev = new int[n];
        Arrays.fill(dist, Double.POSITIVE_INFINITY);
        Arrays.fill(prev, -1);
        boolean[] done = new boolean[n];
        dist[from] = 0;
        PriorityQueue<double[]> queue = new PriorityQueue<>((x, y) -> Double.compare(x[0], y[0]));
        queue.add(new double[] {0, from});
        while (!queue.isEmpty()) {
            double[] top = queue.poll();
            int u = (int) top[1];
            if (done[u]) continue;
            done[u] = true;
            if (u == to) break;
            for (int k = 0, deg = topology.degree(u); k < deg; k++) {
                int w = topology.neighbor(u, k);
                if (done[w]) continue;
                double d = dist[u] + distance(mesh, u, w);
                if (d < dist[w]) {
                    dist[w] = d;
                    prev[w] = u;
                    queue.add(new double[] {d, w});
                }
            }
        }
        if (!done[to]) throw new IllegalArgumentException("vertex " + to + " cannot be reached from vertex " + from + " on the mesh");
        int len = 1;
        for (int v = to; v != from; v = prev[v]) len++;
        int[] path = new int[len];
        int k = len - 1;
        for (int v = to; ; v = prev[v]) {
            path[k--] = v;
            if (v == from) break;
        }
        return path;
    }

    static double distance(Mesh mesh, int a, int b) {
        double dx = mesh.x(a) - mesh.x(b), dy = mesh.y(a) - mesh.y(b), dz = mesh.z(a) - mesh.z(b);
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    public boolean isClosed() { return closed; }
    /** Number of chain vertices #C. */
    public int size() { return vertices.length; }
    /** The ordered vertex chain (a closed chain does not repeat its first vertex), a copy. */
    public int[] vertices() { return vertices.clone(); }
    public int vertex(int k) { return vertices[k]; }
    /** Cumulative 3D arc length at chain vertex k (k = #C on a closed path: the full loop). */
    public double arcLength(int k) { return arcLength[k]; }
    /** The cumulative arc lengths, a copy (#C, or #C + 1 when closed). */
    public double[] arcLengths() { return arcLength.clone(); }
    /** Total length (of the full loop when closed). */
    public double length() { return arcLength[arcLength.length - 1]; }
    /** Number of feature points #P. */
    public int featureCount() { return featureIndex.length; }
    /** Position in the chain of feature point j. */
    public int featureIndex(int j) { return featureIndex[j]; }
    /** The chain positions of the feature points, a copy. */
    public int[] featureIndices() { return featureIndex.clone(); }

    /**
     * Arc-length position of chain vertex k within its segment: j + t, where j is the feature point
     * that starts the segment and t in [0, 1) the fraction of that segment's 3D length.
     * When several feature points snap to one vertex, that vertex belongs to the last of them
     * (their segments have zero length).
     */
    public double segmentParameter(int k) {
        int p = featureIndex.length;
        int segments = closed ? p : p - 1;
        int j = segments - 1;
        for (int s = 0; s < segments; s++) {
            int end = s + 1 < p ? featureIndex[s + 1] : vertices.length;
            if (k < end) { j = s; break; }
        }
        int startK = featureIndex[j];
        int endK = j + 1 < p ? featureIndex[j + 1] : vertices.length;
        double len = arcLength[endK] - arcLength[startK];
        double t = len > 0 ? (arcLength[k] - arcLength[startK]) / len : 0;
        if (!closed && j == segments - 1 && k == vertices.length - 1) return segments; // the last feature point
        return j + t;
    }
}
