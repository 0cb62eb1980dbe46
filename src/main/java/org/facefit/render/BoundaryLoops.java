package org.facefit.render;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The open boundary of a triangle mesh, grouped into connected loops (the head's neck, eye and mouth
 * openings): edges used by exactly one triangle, joined at shared vertices. Works on GL vertices
 * mapped back to mesh vertices, so that a vertex split at a UV seam does not open the mesh there.
 */
final class BoundaryLoops {
    private BoundaryLoops() {
    }

    /**
     * @param indices      triangles over GL vertices
     * @param meshVertexOf per GL vertex its mesh vertex, or null if they are the same
     * @param glVertices   number of GL vertices
     * @return per loop the GL vertices on it (one per mesh vertex)
     */
    static int[][] of(int[] indices, int[] meshVertexOf, int glVertices) {
        EdgeTable uses = new EdgeTable(indices.length);
        int meshVertices = 0;
        int[] rep = new int[0];
        for (int i = 0; i < indices.length; i++) meshVertices = Math.max(meshVertices, mesh(indices[i], meshVertexOf) + 1);
        rep = new int[meshVertices];
        Arrays.fill(rep, -1);
        for (int t = 0; t < indices.length / 3; t++) {
            for (int k = 0; k < 3; k++) {
                int g = indices[3 * t + k];
                int a = mesh(g, meshVertexOf), b = mesh(indices[3 * t + (k + 1) % 3], meshVertexOf);
                if (rep[a] < 0) rep[a] = g;
                uses.add(EdgeTable.key(a, b), 1);
            }
        }
        int[] parent = new int[meshVertices];
        Arrays.fill(parent, -1);
        uses.forEach((a, b, count) -> {
            if (count != 1) return;
            if (parent[a] < 0) parent[a] = a;
            if (parent[b] < 0) parent[b] = b;
            parent[find(parent, a)] = find(parent, b);
        });
        Map<Integer, List<Integer>> groups = new HashMap<>();
        for (int v = 0; v < meshVertices; v++) {
            if (parent[v] >= 0) groups.computeIfAbsent(find(parent, v), r -> new ArrayList<>()).add(rep[v]);
        }
        int[][] out = new int[groups.size()][];
        int l = 0;
        for (List<Integer> g : groups.values()) out[l++] = g.stream().mapToInt(Integer::intValue).toArray();
        return out;
    }

    private static int mesh(int g, int[] meshVertexOf) {
        return meshVertexOf == null ? g : meshVertexOf[g];
    }

    private static int find(int[] parent, int v) {
        while (parent[v] != v) {
            parent[v] = parent[parent[v]];
            v = parent[v];
        }
        return v;
    }
}
