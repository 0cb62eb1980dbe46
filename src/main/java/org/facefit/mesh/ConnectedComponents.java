package org.facefit.mesh;

import java.util.Arrays;

/**
 * Connected components of a mesh, by triangles (joined across shared edges, including non-manifold
 * ones) and by vertices (joined by edges; an unreferenced vertex is a component of its own).
 *
 * <p>Labels are 0…count−1, numbered in order of the smallest triangle (or vertex) id in each
 * component. Degenerate triangles get label −1 in {@link #ofTriangles(MeshTopology)}.
 */
public final class ConnectedComponents {
    private final int count;
    private final int[] labels;
    private final int[] sizes;

    private ConnectedComponents(int[] labels, int count) {
        this.labels = labels;
        this.count = count;
        this.sizes = new int[count];
        for (int l : labels) if (l >= 0) sizes[l]++;
    }

    /** Components of the triangles, joined across edges. */
    public static ConnectedComponents ofTriangles(MeshTopology topo) {
        int f = topo.triangleCount();
        UnionFind uf = new UnionFind(f);
        for (int e = 0; e < topo.edgeCount(); e++) {
            int t0 = topo.edgeTriangle(e, 0);
            for (int k = 1; k < topo.edgeTriangleCount(e); k++) uf.union(t0, topo.edgeTriangle(e, k));
        }
        int[] labels = new int[f];
        boolean[] skip = new boolean[f];
        for (int t = 0; t < f; t++) skip[t] = topo.isDegenerate(t);
        return new ConnectedComponents(labels, uf.label(labels, skip));
    }

    /** Components of the vertices, joined by edges; unreferenced vertices are singletons. */
    public static ConnectedComponents ofVertices(MeshTopology topo) {
        int v = topo.vertexCount();
        UnionFind uf = new UnionFind(v);
        for (int e = 0; e < topo.edgeCount(); e++) uf.union(topo.edgeA(e), topo.edgeB(e));
        int[] labels = new int[v];
        return new ConnectedComponents(labels, uf.label(labels, null));
    }

    public int count() { return count; }
    /** The component of element i (triangle or vertex), or −1 for a degenerate triangle. */
    public int label(int i) { return labels[i]; }
    /** #elements labels, a fresh array. */
    public int[] labels() { return labels.clone(); }
    /** Number of elements in component k. */
    public int size(int k) { return sizes[k]; }

    /** Union–find with path halving and union by size. */
    static final class UnionFind {
        private final int[] parent, size;

        UnionFind(int n) {
            parent = new int[n];
            size = new int[n];
            for (int i = 0; i < n; i++) { parent[i] = i; size[i] = 1; }
        }

        int find(int i) {
            while (parent[i] != i) {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            return i;
        }

        void union(int i, int j) {
            int a = find(i), b = find(j);
            if (a == b) return;
            if (size[a] < size[b]) { int s = a; a = b; b = s; }
            parent[b] = a;
            size[a] += size[b];
        }

        /** Writes dense labels in order of first element; skipped elements get −1. Returns the count. */
        int label(int[] out, boolean[] skip) {
            int[] rootLabel = new int[parent.length];
            Arrays.fill(rootLabel, -1);
            int n = 0;
            for (int i = 0; i < parent.length; i++) {
                if (skip != null && skip[i]) { out[i] = -1; continue; }
                int r = find(i);
                if (rootLabel[r] < 0) rootLabel[r] = n++;
                out[i] = rootLabel[r];
            }
            return n;
        }
    }
}
