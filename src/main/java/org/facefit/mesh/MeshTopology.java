package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Connectivity of a triangle mesh, built once: undirected edges with their incident triangles,
 * vertex one-rings and vertex–triangle incidence (compressed rows), and boundary loops.
 *
 * <p>Shapes: #E edges, each with two vertex ids ({@code a < b}) and up to two incident triangles
 * (more on a non-manifold edge: {@link #edgeTriangleCount(int)} counts them all).
 */
public final class MeshTopology {
    private final int vertexCount;
    private final int[] edgeA, edgeB;
    private final int[] edgeTri0, edgeTri1, edgeTriCount;
    /** Per triangle corner c: the edge from corner c to corner c+1. */
    private final int[] triangleEdges;
    private final int[] ringStart, ring;
    private final int[] vtStart, vt;
    private final List<int[]> boundaryLoops;

    private MeshTopology(int[] triangles, int vertexCount) {
        this.vertexCount = vertexCount;
        int f = triangles.length / 3;
        Map<Long, Integer> index = new HashMap<>(triangles.length * 2);
        int[] a = new int[triangles.length], b = new int[triangles.length];
        int[] t0 = new int[triangles.length], t1 = new int[triangles.length], tc = new int[triangles.length];
        triangleEdges = new int[triangles.length];
        int e = 0;
        for (int t = 0; t < f; t++) {
            for (int c = 0; c < 3; c++) {
                int u = triangles[3 * t + c], w = triangles[3 * t + (c + 1) % 3];
                int lo = Math.min(u, w), hi = Math.max(u, w);
                long key = ((long) lo << 32) | (hi & 0xffffffffL);
                Integer id = index.get(key);
                if (id == null) {
                    id = e++;
                    index.put(key, id);
                    a[id] = lo;
                    b[id] = hi;
                    t0[id] = t;
                    t1[id] = -1;
                } else if (tc[id] == 1) {
                    t1[id] = t;
                }
                tc[id]++;
                triangleEdges[3 * t + c] = id;
            }
        }
        edgeA = Arrays.copyOf(a, e);
        edgeB = Arrays.copyOf(b, e);
        edgeTri0 = Arrays.copyOf(t0, e);
        edgeTri1 = Arrays.copyOf(t1, e);
        edgeTriCount = Arrays.copyOf(tc, e);

        int[] deg = new int[vertexCount + 1];
        for (int i = 0; i < e; i++) { deg[edgeA[i]]++; deg[edgeB[i]]++; }
        ringStart = prefix(deg, vertexCount);
        ring = new int[2 * e];
        int[] fill = Arrays.copyOf(ringStart, vertexCount);
        for (int i = 0; i < e; i++) {
            ring[fill[edgeA[i]]++] = edgeB[i];
            ring[fill[edgeB[i]]++] = edgeA[i];
        }
        int[] tdeg = new int[vertexCount + 1];
        for (int v : triangles) tdeg[v]++;
        vtStart = prefix(tdeg, vertexCount);
        vt = new int[triangles.length];
        int[] tfill = Arrays.copyOf(vtStart, vertexCount);
        for (int i = 0; i < triangles.length; i++) vt[tfill[triangles[i]]++] = i / 3;
        boundaryLoops = traceBoundaries(triangles);
    }

    private static int[] prefix(int[] counts, int n) {
        int[] start = new int[n + 1];
        for (int i = 0; i < n; i++) start[i + 1] = start[i] + counts[i];
        return start;
    }

    /** Builds the topology of a mesh. */
    public static MeshTopology of(Mesh mesh) {
        return new MeshTopology(mesh.triangles(), mesh.vertexCount());
    }

    /** Builds the topology of #F by 3 triangles over {@code vertexCount} vertices. */
    public static MeshTopology of(int[] triangles, int vertexCount) {
        return new MeshTopology(triangles, vertexCount);
    }

    /**
     * Follows boundary half-edges (those of edges with one triangle) in the triangles' own
     * direction, so each loop runs the same way as the surface's orientation.
     */
    private List<int[]> traceBoundaries(int[] triangles) {
        Map<Integer, Integer> next = new HashMap<>();
        int f = triangles.length / 3;
        for (int t = 0; t < f; t++) {
            for (int c = 0; c < 3; c++) {
                int e = triangleEdges[3 * t + c];
                if (edgeTriCount[e] == 1) {
                    next.put(triangles[3 * t + c], triangles[3 * t + (c + 1) % 3]);
                }
            }
        }
        List<int[]> loops = new ArrayList<>();
        boolean[] seen = new boolean[vertexCount];
        int[] starts = next.keySet().stream().mapToInt(Integer::intValue).sorted().toArray();
        for (int s : starts) {
            if (seen[s]) continue;
            List<Integer> loop = new ArrayList<>();
            int v = s;
            while (v >= 0 && !seen[v]) {
                seen[v] = true;
                loop.add(v);
                Integer n = next.get(v);
                v = n == null ? -1 : n;
            }
            loops.add(loop.stream().mapToInt(Integer::intValue).toArray());
        }
        loops.sort((x, y) -> Integer.compare(y.length, x.length));
        return List.copyOf(loops);
    }

    public int vertexCount() { return vertexCount; }
    public int edgeCount() { return edgeA.length; }
    /** The smaller vertex id of edge e. */
    public int edgeA(int e) { return edgeA[e]; }
    /** The larger vertex id of edge e. */
    public int edgeB(int e) { return edgeB[e]; }
    /** How many triangles share edge e: 1 on the boundary, 2 inside, more where non-manifold. */
    public int edgeTriangleCount(int e) { return edgeTriCount[e]; }
    /** The first (k = 0) or second (k = 1) triangle of edge e, or -1. */
    public int edgeTriangle(int e, int k) { return k == 0 ? edgeTri0[e] : edgeTri1[e]; }
    public boolean isBoundaryEdge(int e) { return edgeTriCount[e] == 1; }
    /** The edge from corner c to corner (c+1) mod 3 of triangle t. */
    public int triangleEdge(int t, int c) { return triangleEdges[3 * t + c]; }

    /** Number of one-ring neighbours of v. */
    public int degree(int v) { return ringStart[v + 1] - ringStart[v]; }
    /** The k-th one-ring neighbour of v (unordered). */
    public int neighbor(int v, int k) { return ring[ringStart[v] + k]; }
    /** The one-ring of v, a fresh array. */
    public int[] neighbors(int v) { return Arrays.copyOfRange(ring, ringStart[v], ringStart[v + 1]); }
    /** The triangles around v, a fresh array. */
    public int[] vertexTriangles(int v) { return Arrays.copyOfRange(vt, vtStart[v], vtStart[v + 1]); }

    /**
     * The boundary loops, longest first; each an ordered array of vertex ids, oriented like the
     * triangles that own its edges. For a non-manifold boundary the walk is best-effort.
     */
    public List<int[]> boundaryLoops() { return boundaryLoops; }

    public boolean isBoundaryVertex(int v) {
        for (int k = ringStart[v]; k < ringStart[v + 1]; k++) {
            int u = ring[k];
            int e = edgeBetween(v, u);
            if (e >= 0 && edgeTriCount[e] == 1) return true;
        }
        return false;
    }

    /** The edge between u and w, or -1. */
    public int edgeBetween(int u, int w) {
        for (int i = vtStart[u]; i < vtStart[u + 1]; i++) {
            int t = vt[i];
            for (int c = 0; c < 3; c++) {
                int e = triangleEdges[3 * t + c];
                if ((edgeA[e] == u && edgeB[e] == w) || (edgeA[e] == w && edgeB[e] == u)) return e;
            }
        }
        return -1;
    }
}
