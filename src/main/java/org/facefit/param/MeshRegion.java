package org.facefit.param;

import java.util.Arrays;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * A set of triangles of a mesh — the part to flatten — with its vertices and boundary loops.
 *
 * <p>Typical use: {@link #floodFill} from a seed triangle inside a closed contour (a loop of vertex
 * ids on the mesh, e.g. the face border), never crossing a contour edge; inner contours (eyes,
 * mouth) may be passed too: they are not crossed either, so what lies inside them is left out
 * when the seed is outside them.
 */
public final class MeshRegion {
    private final int vertexCount;
    private final int[] triangleIds;
    private final int[] triangles;
    private final int[] vertices;
    private final boolean[] inRegion;
    private final List<int[]> loops;

    private MeshRegion(Mesh mesh, int[] triangleIds) {
        this.vertexCount = mesh.vertexCount();
        this.triangleIds = triangleIds;
        this.triangles = new int[3 * triangleIds.length];
        inRegion = new boolean[vertexCount];
        for (int k = 0; k < triangleIds.length; k++) {
            for (int c = 0; c < 3; c++) {
                int v = mesh.vertex(triangleIds[k], c);
                triangles[3 * k + c] = v;
                inRegion[v] = true;
            }
        }
        int n = 0;
        for (boolean b : inRegion) if (b) n++;
        vertices = new int[n];
        n = 0;
        for (int v = 0; v < vertexCount; v++) if (inRegion[v]) vertices[n++] = v;
        loops = MeshTopology.of(triangles, vertexCount).boundaryLoops();
    }

    /** The region made of the given triangle ids of the mesh. */
    public static MeshRegion of(Mesh mesh, int[] triangleIds) {
        int[] ids = triangleIds.clone();
        Arrays.sort(ids);
        int n = 0;
        for (int i = 0; i < ids.length; i++) if (i == 0 || ids[i] != ids[i - 1]) ids[n++] = ids[i];
        ids = Arrays.copyOf(ids, n);
        for (int t : ids) if (t < 0 || t >= mesh.triangleCount()) throw new IllegalArgumentException("no triangle " + t);
        if (ids.length == 0) throw new IllegalArgumentException("empty region");
        return new MeshRegion(mesh, ids);
    }

    /** The whole mesh. */
    public static MeshRegion all(Mesh mesh) {
        int[] ids = new int[mesh.triangleCount()];
        for (int t = 0; t < ids.length; t++) ids[t] = t;
        return new MeshRegion(mesh, ids);
    }

    /**
     * The triangles reachable from {@code seedTriangle} across edges that are on none of the closed
     * {@code contours} (each a loop of vertex ids; consecutive ids and last–first must be mesh edges).
     */
    public static MeshRegion floodFill(Mesh mesh, MeshTopology topology, List<int[]> contours, int seedTriangle) {
        boolean[] blocked = new boolean[topology.edgeCount()];
        for (int[] c : contours) {
            for (int k = 0; k < c.length; k++) {
                int a = c[k], b = c[(k + 1) % c.length];
                int e = topology.edgeBetween(a, b);
                if (e < 0) throw new IllegalArgumentException("contour step " + a + "→" + b + " is not a mesh edge");
                blocked[e] = true;
            }
        }
        boolean[] seen = new boolean[mesh.triangleCount()];
        int[] queue = new int[mesh.triangleCount()];
        int head = 0, tail = 0;
        queue[tail++] = seedTriangle;
        seen[seedTriangle] = true;
        while (head < tail) {
            int t = queue[head++];
            for (int c = 0; c < 3; c++) {
                int e = topology.triangleEdge(t, c);
                if (e < 0 || blocked[e]) continue; // a degenerate triangle has no edges to cross
                for (int k = 0; k < Math.min(2, topology.edgeTriangleCount(e)); k++) {
                    int u = topology.edgeTriangle(e, k);
                    if (u >= 0 && !seen[u]) { seen[u] = true; queue[tail++] = u; }
                }
            }
        }
        int[] ids = new int[tail];
        for (int t = 0, w = 0; t < seen.length; t++) if (seen[t]) ids[w++] = t;
        return new MeshRegion(mesh, ids);
    }

    /** Vertex count of the whole mesh. */
    public int meshVertexCount() { return vertexCount; }
    /** The mesh triangle ids of the region, sorted (a copy). */
    public int[] triangleIds() { return triangleIds.clone(); }
    /** The region's triangles as #F by 3 vertex ids (a copy). */
    public int[] triangles() { return triangles.clone(); }
    int[] trianglesView() { return triangles; }
    /** The region's vertex ids, sorted (a copy). */
    public int[] vertices() { return vertices.clone(); }
    public boolean contains(int vertex) { return inRegion[vertex]; }
    /** The boundary loops of the region, longest (most vertices) first, oriented like its triangles. */
    public List<int[]> boundaryLoops() { return loops; }

    /** The loop with the greatest 3D length: the outer border of a face-like region. */
    public int[] outerLoop(double[] positions) {
        int[] best = null;
        double bestLen = -1;
        for (int[] l : loops) {
            double len = BoundaryMapping.loopLength(positions, l);
            if (len > bestLen) { bestLen = len; best = l; }
        }
        if (best == null) throw new IllegalStateException("the region has no boundary (a closed surface cannot be flattened)");
        return best;
    }
}
