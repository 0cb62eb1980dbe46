package org.facefit.tools;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * Breadth-first walks over a head's vertices for {@link ReferenceFaceBuilder}: the graph of the OBJ's quad edges,
 * ring distances from a set of vertices (over the quad edges or every mesh edge), and the vertices reachable from
 * one without crossing a loop.
 */
final class VertexRings {
    private VertexRings() {
    }

    /** The edges of the OBJ's quads (the triangulation's diagonals left out), as neighbour lists. */
    static int[][] quadGraph(Mesh head) {
        Map<Long, Integer> faceOfEdge = new HashMap<>();
        Set<Long> diagonal = new HashSet<>();
        int[] tri = head.triangles(), src = head.triangleSourceFaces();
        for (int t = 0; t < head.triangleCount(); t++) {
            for (int k = 0; k < 3; k++) {
                int a = tri[3 * t + k], b = tri[3 * t + (k + 1) % 3];
                long key = (long) Math.min(a, b) * head.vertexCount() + Math.max(a, b);
                Integer f = faceOfEdge.putIfAbsent(key, src[t]);
                if (f != null && f == src[t]) diagonal.add(key);
            }
        }
        List<List<Integer>> nb = new ArrayList<>();
        for (int v = 0; v < head.vertexCount(); v++) nb.add(new ArrayList<>());
        for (long key : faceOfEdge.keySet()) {
            if (diagonal.contains(key)) continue;
            int a = (int) (key / head.vertexCount()), b = (int) (key % head.vertexCount());
            nb.get(a).add(b);
            nb.get(b).add(a);
        }
        int[][] out = new int[head.vertexCount()][];
        for (int v = 0; v < out.length; v++) out[v] = nb.get(v).stream().mapToInt(Integer::intValue).toArray();
        return out;
    }

    /** Quad-edge ring distance of every vertex from a set of vertices ({@code neighbours}: {@link #quadGraph}). */
    static int[] distances(int[][] neighbours, int[] from) {
        int[] d = new int[neighbours.length];
        Arrays.fill(d, Integer.MAX_VALUE);
        ArrayDeque<Integer> q = new ArrayDeque<>();
        for (int v : from) { d[v] = 0; q.add(v); }
        while (!q.isEmpty()) {
            int u = q.poll();
            for (int w : neighbours[u]) if (d[w] == Integer.MAX_VALUE) { d[w] = d[u] + 1; q.add(w); }
        }
        return d;
    }

    /** Edge-ring distance of every vertex from {@code loop}. */
    static int[] distances(MeshTopology topo, int[] loop) {
        int[] d = new int[topo.vertexCount()];
        Arrays.fill(d, Integer.MAX_VALUE);
        ArrayDeque<Integer> q = new ArrayDeque<>();
        for (int v : loop) { d[v] = 0; q.add(v); }
        while (!q.isEmpty()) {
            int u = q.poll();
            for (int w : topo.neighbors(u)) if (d[w] == Integer.MAX_VALUE) { d[w] = d[u] + 1; q.add(w); }
        }
        return d;
    }

    /** Vertices reachable from {@code start} without crossing the loop {@code border} (the loop included). */
    static boolean[] reachable(MeshTopology topo, int start, int[] border) {
        boolean[] wall = new boolean[topo.vertexCount()], seen = new boolean[topo.vertexCount()];
        for (int v : border) wall[v] = true;
        ArrayDeque<Integer> q = new ArrayDeque<>();
        q.add(start);
        seen[start] = true;
        while (!q.isEmpty()) {
            int u = q.poll();
            if (wall[u]) continue;
            for (int w : topo.neighbors(u)) if (!seen[w]) { seen[w] = true; q.add(w); }
        }
        return seen;
    }
}
