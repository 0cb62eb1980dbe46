package org.facefit.mesh;

import java.util.Arrays;
import java.util.List;

/**
 * Connectivity of a triangle mesh, built once: undirected edges with their incident triangles,
 * vertex one-rings and vertex–triangle incidence (compressed rows), a corner table
 * (next / previous / twin corner), and boundary loops.
 *
 * <p>Shapes: #E edges, each with two vertex ids ({@code a < b}) and its incident triangles — one on
 * the boundary, two inside, more on a non-manifold edge ({@link #edgeTriangleCount(int)}).
 *
 * <p><b>Corners.</b> Corner {@code c = 3 t + i} is corner {@code i} of triangle {@code t}. It also
 * names the half-edge from {@code cornerVertex(c)} to {@code cornerVertex(nextCorner(c))}, which lies
 * on edge {@link #triangleEdge(int, int) triangleEdge(t, i)}. {@link #twin(int)} is the corner of the
 * other triangle on that edge (if exactly two triangles share it).
 *
 * <p><b>Ordered one-rings.</b> For a manifold vertex (one fan of triangles, no edge with more than
 * two triangles) {@link #neighbor(int, int)}, {@link #neighbors(int)} and {@link #vertexTriangles(int)}
 * are in angular order around the vertex: counter-clockwise seen from outside where the orientation is
 * consistent. For an interior vertex with ring r<sub>0</sub>…r<sub>k−1</sub>, fan triangle i spans
 * r<sub>i</sub>, r<sub>(i+1) mod k</sub>; for a boundary vertex the ring starts and ends at the two
 * boundary neighbours and fan triangle i spans r<sub>i</sub>, r<sub>i+1</sub> (k−1 triangles). This is
 * the order mean value coordinates need (Floater 2003, Eq. 5.1: the angles between consecutive ring
 * vertices). For a non-manifold vertex the ring is in no particular order.
 *
 * <p><b>Degenerate triangles</b> (a repeated vertex index) take no part: their {@code triangleEdge}
 * is −1 and they appear in no vertex's triangle list. {@link MeshValidation} reports them.
 *
 * <p>Construction is O(#F + #V) with primitive arrays only: half-edges are bucketed by their smaller
 * vertex (counting sort) and deduplicated per bucket, no hash map and no boxing, so meshes of millions
 * of triangles build in well under a second (figures in docs/benchmarks/core.md).
 */
public final class MeshTopology {
    /** Vertex kinds, see {@link #isManifoldVertex(int)}. */
    private static final byte ISOLATED = 0, INTERIOR = 1, BOUNDARY = 2, NON_MANIFOLD = 3;

    private final int vertexCount;
    private final int[] triangles;
    private final int[] edgeA, edgeB, edgeTriCount;
    /** Edge → the corners (half-edges) on it, compressed rows. */
    private final int[] edgeCornerStart, edgeCorners;
    /** Per triangle corner c: the edge from corner c to corner c+1, or -1 for a degenerate triangle. */
    private final int[] triangleEdges;
    private final int[] ringStart, ring, ringEdge;
    private final int[] vtStart, vt;
    private final byte[] vertexKind;
    private final int[] fanCount;
    private final List<int[]> boundaryLoops;

    private MeshTopology(int[] triangles, int vertexCount) {
        if (triangles.length % 3 != 0) throw new IllegalArgumentException("triangles length is not a multiple of 3");
        this.vertexCount = vertexCount;
        this.triangles = triangles;
        int f = triangles.length / 3;
        triangleEdges = new int[triangles.length];

        // 1. Edges, numbered in order of first appearance, with the corners on each (MeshEdges).
        MeshEdges edges = new MeshEdges(triangles, vertexCount, triangleEdges);
        edgeA = edges.edgeA;
        edgeB = edges.edgeB;
        edgeTriCount = edges.edgeTriCount;
        edgeCornerStart = edges.edgeCornerStart;
        edgeCorners = edges.edgeCorners;
        int e = edgeA.length;

        // 2. One-ring rows (filled in step 4: in fan order where possible, else in edge order).
        int[] deg = new int[vertexCount];
        for (int i = 0; i < e; i++) { deg[edgeA[i]]++; deg[edgeB[i]]++; }
        ringStart = prefix(deg, vertexCount);
        ring = new int[2 * e];
        ringEdge = new int[2 * e];

        // 3. Vertex → triangles (non-degenerate ones).
        int[] tdeg = new int[vertexCount];
        for (int c = 0; c < triangles.length; c++) if (triangleEdges[c] >= 0) tdeg[triangles[c]]++;
        vtStart = prefix(tdeg, vertexCount);
        vt = new int[vtStart[vertexCount]];
        int[] tfill = Arrays.copyOf(vtStart, vertexCount);
        for (int c = 0; c < triangles.length; c++) if (triangleEdges[c] >= 0) vt[tfill[triangles[c]]++] = c / 3;

        // 4. Fans: order the rings of manifold vertices, classify every vertex.
        vertexKind = new byte[vertexCount];
        fanCount = new int[vertexCount];
        orderFans(f);

        boundaryLoops = BoundaryTrace.loops(triangles, vertexCount, edges);
    }

    /** Row starts (length n + 1) of compressed rows with the given counts. */
    static int[] prefix(int[] counts, int n) {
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

    /** The edge of triangle t between its vertices v and u (both in t), or -1. */
    private int edgeIn(int t, int v, int u) {
        int lo = Math.min(v, u), hi = Math.max(v, u);
        for (int c = 0; c < 3; c++) {
            int e = triangleEdges[3 * t + c];
            if (e >= 0 && edgeA[e] == lo && edgeB[e] == hi) return e;
        }
        return -1;
    }

    private int otherTriangle(int e, int t) {
        int s = edgeCornerStart[e];
        int t0 = edgeCorners[s] / 3, t1 = edgeCorners[s + 1] / 3;
        return t0 == t ? t1 : t0;
    }

    /**
     * Walks the fans of every vertex across edges with exactly two triangles. A vertex with one fan
     * and no edge of more than two triangles is manifold; its ring and triangle list are rewritten in
     * walk order.
     */
    private void orderFans(int f) {
        int maxDeg = 0;
        for (int v = 0; v < vertexCount; v++) maxDeg = Math.max(maxDeg, vtStart[v + 1] - vtStart[v]);
        int[] oRing = new int[maxDeg + 2], oEdge = new int[maxDeg + 2], oTri = new int[maxDeg + 2];
        // a. The common case first: interior vertices with one closed fan, from the corner table alone.
        boolean[] slow = new boolean[vertexCount];
        int slowCount = 0;
        for (int v = 0; v < vertexCount; v++) {
            if (vtStart[v] == vtStart[v + 1]) {
                vertexKind[v] = ISOLATED;
            } else if (walkClosedFan(v, oRing, oEdge, oTri)) {
                fanCount[v] = 1;
                vertexKind[v] = INTERIOR;
            } else {
                slow[v] = true;
                slowCount++;
            }
        }
        if (slowCount == 0) return;
        // b. Unordered rows for the others, in edge order.
        int[] fill = Arrays.copyOf(ringStart, vertexCount);
        for (int i = 0; i < edgeA.length; i++) {
            int va = edgeA[i], vb = edgeB[i];
            if (slow[va]) { int k = fill[va]++; ring[k] = vb; ringEdge[k] = i; }
            if (slow[vb]) { int k = fill[vb]++; ring[k] = va; ringEdge[k] = i; }
        }
        // c. Boundary and non-manifold vertices: walk every fan, starting from boundary edges.
        int[] stamp = new int[f];
        for (int v = 0; v < vertexCount; v++) {
            if (!slow[v]) continue;
            int t0 = vtStart[v], t1 = vtStart[v + 1];
            boolean nonManifoldEdge = false, boundary = false;
            for (int k = ringStart[v]; k < ringStart[v + 1]; k++) {
                int c = edgeTriCount[ringEdge[k]];
                if (c > 2) nonManifoldEdge = true;
                if (c == 1) boundary = true;
            }
            int mark = v + 1;
            int fans = 0, n = 0, nt = 0;
            // Pass 0: fans that start at a boundary edge (v, next); pass 1: at (prev, v); pass 2: closed fans.
            for (int pass = 0; pass < 3; pass++) {
                for (int i = t0; i < t1; i++) {
                    int t = vt[i];
                    if (stamp[t] == mark) continue;
                    int cv = cornerOf(t, v);
                    int next = triangles[3 * t + (cv + 1) % 3], prev = triangles[3 * t + (cv + 2) % 3];
                    int x;
                    if (pass == 0) {
                        if (edgeTriCount[edgeIn(t, v, next)] == 2) continue;
                        x = next;
                    } else if (pass == 1) {
                        if (edgeTriCount[edgeIn(t, v, prev)] == 2) continue;
                        x = prev;
                    } else {
                        x = next;
                    }
                    fans++;
                    // Walk this fan.
                    if (n < oRing.length) { oRing[n] = x; oEdge[n] = edgeIn(t, v, x); }
                    n++;
                    int x0 = x;
                    while (true) {
                        stamp[t] = mark;
                        if (nt < oTri.length) oTri[nt] = t;
                        nt++;
                        int y = third(t, v, x);
                        int ey = edgeIn(t, v, y);
                        if (y == x0 && pass == 2) break;
                        if (n < oRing.length) { oRing[n] = y; oEdge[n] = ey; }
                        n++;
                        if (edgeTriCount[ey] != 2) break;
                        int tn = otherTriangle(ey, t);
                        if (stamp[tn] == mark) break;
                        t = tn;
                        x = y;
                    }
                }
            }
            fanCount[v] = fans;
            int degree = ringStart[v + 1] - ringStart[v];
            if (!nonManifoldEdge && fans == 1 && n == degree && nt == t1 - t0) {
                vertexKind[v] = boundary ? BOUNDARY : INTERIOR;
                System.arraycopy(oRing, 0, ring, ringStart[v], n);
                System.arraycopy(oEdge, 0, ringEdge, ringStart[v], n);
                System.arraycopy(oTri, 0, vt, t0, nt);
            } else {
                vertexKind[v] = NON_MANIFOLD;
            }
        }
    }

    /**
     * The common case, an interior vertex: walks one closed fan from its first triangle using the
     * corner table only. Returns false (and leaves the slow path to classify v) on reaching an edge
     * without exactly two triangles, or if the fan does not close after covering all of v's triangles.
     */
    private boolean walkClosedFan(int v, int[] oRing, int[] oEdge, int[] oTri) {
        int t0 = vtStart[v], m = vtStart[v + 1] - t0;
        int degree = ringStart[v + 1] - ringStart[v];
        if (degree != m || m > oTri.length) return false;
        int t = vt[t0];
        int c = 3 * t + cornerOf(t, v);
        int x = triangles[nextCorner(c)];
        if (edgeTriCount[triangleEdges[c]] != 2) return false; // the closing edge (v, x0)
        int x0 = x;
        int n = 0;
        while (n < m) {
            int cn = nextCorner(c), cp = prevCorner(c);
            int y, ex, ey;
            if (triangles[cn] == x) { y = triangles[cp]; ex = triangleEdges[c]; ey = triangleEdges[cp]; }
            else { y = triangles[cn]; ex = triangleEdges[cp]; ey = triangleEdges[c]; }
            oRing[n] = x;
            oEdge[n] = ex;
            oTri[n] = t;
            n++;
            if (y == x0) break;
            if (edgeTriCount[ey] != 2) return false;
            int s = edgeCornerStart[ey];
            int o = edgeCorners[s] / 3 == t ? edgeCorners[s + 1] : edgeCorners[s];
            t = o / 3;
            // The corner of the next triangle at v is the twin corner or the one after it.
            c = triangles[o] == v ? o : nextCorner(o);
            if (triangles[c] != v) c = prevCorner(o);
            x = y;
        }
        if (n != m) return false;
        System.arraycopy(oRing, 0, ring, ringStart[v], n);
        System.arraycopy(oEdge, 0, ringEdge, ringStart[v], n);
        System.arraycopy(oTri, 0, vt, t0, n);
        return true;
    }

    private int cornerOf(int t, int v) {
        return triangles[3 * t] == v ? 0 : triangles[3 * t + 1] == v ? 1 : 2;
    }

    private int third(int t, int v, int x) {
        for (int c = 0; c < 3; c++) {
            int w = triangles[3 * t + c];
            if (w != v && w != x) return w;
        }
        return -1;
    }

    public int vertexCount() { return vertexCount; }
    public int triangleCount() { return triangles.length / 3; }
    public int edgeCount() { return edgeA.length; }
    /** The smaller vertex id of edge e. */
    public int edgeA(int e) { return edgeA[e]; }
    /** The larger vertex id of edge e. */
    public int edgeB(int e) { return edgeB[e]; }
    /** How many triangles share edge e: 1 on the boundary, 2 inside, more where non-manifold. */
    public int edgeTriangleCount(int e) { return edgeTriCount[e]; }
    /** The k-th triangle of edge e (in triangle order), or -1 if it has no k-th triangle. */
    public int edgeTriangle(int e, int k) {
        return k < edgeTriCount[e] ? edgeCorners[edgeCornerStart[e] + k] / 3 : -1;
    }
    /** The k-th corner (half-edge) on edge e, k &lt; {@link #edgeTriangleCount(int)}. */
    public int edgeCorner(int e, int k) { return edgeCorners[edgeCornerStart[e] + k]; }
    public boolean isBoundaryEdge(int e) { return edgeTriCount[e] == 1; }
    /** The edge from corner c to corner (c+1) mod 3 of triangle t, or -1 if t is degenerate. */
    public int triangleEdge(int t, int c) { return triangleEdges[3 * t + c]; }
    /** Whether triangle t repeats a vertex (and so takes no part in the topology). */
    public boolean isDegenerate(int t) { return triangleEdges[3 * t] < 0; }

    /** The next corner in the same triangle: 3t+0 → 3t+1 → 3t+2 → 3t+0. */
    public static int nextCorner(int c) { return c % 3 == 2 ? c - 2 : c + 1; }
    /** The previous corner in the same triangle. */
    public static int prevCorner(int c) { return c % 3 == 0 ? c + 2 : c - 1; }
    /** The vertex at corner c. */
    public int cornerVertex(int c) { return triangles[c]; }

    /**
     * The corner of the neighbouring triangle across half-edge c (from corner c to the next corner):
     * the other corner on the same edge, or -1 on a boundary, non-manifold or degenerate edge. With
     * consistent orientation the twin runs the other way: {@code cornerVertex(twin(c)) ==
     * cornerVertex(nextCorner(c))}.
     */
    public int twin(int c) {
        int e = triangleEdges[c];
        if (e < 0 || edgeTriCount[e] != 2) return -1;
        int s = edgeCornerStart[e];
        return edgeCorners[s] == c ? edgeCorners[s + 1] : edgeCorners[s];
    }

    /** Number of one-ring neighbours of v. */
    public int degree(int v) { return ringStart[v + 1] - ringStart[v]; }
    /** The k-th one-ring neighbour of v (in angular order if v is manifold). */
    public int neighbor(int v, int k) { return ring[ringStart[v] + k]; }
    /** The edge from v to its k-th neighbour. */
    public int neighborEdge(int v, int k) { return ringEdge[ringStart[v] + k]; }
    /** The one-ring of v, a fresh array (in angular order if v is manifold). */
    public int[] neighbors(int v) { return Arrays.copyOfRange(ring, ringStart[v], ringStart[v + 1]); }
    /** The triangles around v, a fresh array (in fan order if v is manifold). */
    public int[] vertexTriangles(int v) { return Arrays.copyOfRange(vt, vtStart[v], vtStart[v + 1]); }
    /** Number of (non-degenerate) triangles around v. */
    public int vertexTriangleCount(int v) { return vtStart[v + 1] - vtStart[v]; }
    /** The k-th triangle around v (in fan order if v is manifold). */
    public int vertexTriangle(int v, int k) { return vt[vtStart[v] + k]; }

    /**
     * Whether v has exactly one fan of triangles and no edge shared by more than two triangles; only
     * then are its ring and triangles in angular order. An unreferenced vertex is not manifold.
     */
    public boolean isManifoldVertex(int v) { return vertexKind[v] == INTERIOR || vertexKind[v] == BOUNDARY; }

    /** Whether v is referenced by no (non-degenerate) triangle. */
    public boolean isIsolatedVertex(int v) { return vertexKind[v] == ISOLATED; }

    /**
     * The number of fans around v: maximal runs of triangles joined across edges of exactly two
     * triangles. 1 on a manifold vertex; 2 or more on a bow-tie; 0 if unreferenced.
     */
    public int fanCount(int v) { return fanCount[v]; }

    /**
     * The neighbours of a manifold vertex in angular order (see the class comment), with
     * {@link #isBoundaryVertex(int)} telling whether the ring is open (first and last are the
     * boundary neighbours) or closed.
     *
     * @throws IllegalStateException if v is not manifold
     */
    public int[] orderedRing(int v) {
        if (!isManifoldVertex(v)) throw new IllegalStateException("vertex " + v + " is not manifold (" + fanCount[v] + " fans)");
        return neighbors(v);
    }

    /** The triangles of a manifold vertex in fan order, matching {@link #orderedRing(int)}. */
    public int[] orderedFan(int v) {
        if (!isManifoldVertex(v)) throw new IllegalStateException("vertex " + v + " is not manifold (" + fanCount[v] + " fans)");
        return vertexTriangles(v);
    }

    /**
     * The boundary loops, longest first; each an ordered array of vertex ids starting at its smallest,
     * oriented like the triangles that own its edges. For a non-manifold boundary the walk is
     * best-effort.
     */
    public List<int[]> boundaryLoops() { return boundaryLoops; }

    /** Whether v lies on an edge with one triangle. O(degree). */
    public boolean isBoundaryVertex(int v) {
        if (vertexKind[v] == BOUNDARY) return true;
        if (vertexKind[v] == INTERIOR || vertexKind[v] == ISOLATED) return false;
        for (int k = ringStart[v]; k < ringStart[v + 1]; k++) if (edgeTriCount[ringEdge[k]] == 1) return true;
        return false;
    }

    /** The edge between u and w, or -1. O(degree of u). */
    public int edgeBetween(int u, int w) {
        for (int k = ringStart[u]; k < ringStart[u + 1]; k++) if (ring[k] == w) return ringEdge[k];
        return -1;
    }
}
