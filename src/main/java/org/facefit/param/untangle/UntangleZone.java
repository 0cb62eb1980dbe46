package org.facefit.param.untangle;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Where {@link Untangler} works: the vertex-to-triangle adjacency of the mesh, the unpinned vertices
 * within some rings of a set of triangles, its parts connected through triangles, and the triangles
 * touching a part.
 */
final class UntangleZone {
    private final int[] tris;
    private final int vertexCount;
    private final boolean[] pinned;
    private final int[] vtStart, vt;

    /**
     * @param tris   #F by 3 triangles (kept, not copied)
     * @param pinned per vertex: never free (kept, not copied)
     */
    UntangleZone(int[] tris, int vertexCount, boolean[] pinned) {
        int[] start = new int[vertexCount + 1];
        for (int v : tris) start[v + 1]++;
        for (int i = 0; i < vertexCount; i++) start[i + 1] += start[i];
        int[] fill = Arrays.copyOf(start, vertexCount);
        int[] vt = new int[tris.length];
        for (int c = 0; c < tris.length; c++) vt[fill[tris[c]]++] = c / 3;
        this.tris = tris;
        this.vertexCount = vertexCount;
        this.pinned = pinned;
        this.vtStart = start;
        this.vt = vt;
    }

    /** Unpinned vertices within {@code rings} rings of the bad triangles; fills var (−1 = fixed). */
    int[] zone(boolean[] bad, int rings, int[] var) {
        int[] dist = new int[vertexCount];
        Arrays.fill(dist, -1);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (int t = 0; t < bad.length; t++) {
            if (!bad[t]) continue;
            for (int c = 0; c < 3; c++) {
                int v = tris[3 * t + c];
                if (dist[v] < 0) { dist[v] = 0; queue.add(v); }
            }
        }
        while (!queue.isEmpty()) {
            int v = queue.poll();
            if (dist[v] >= rings) continue;
            for (int k = vtStart[v]; k < vtStart[v + 1]; k++) {
                int t = vt[k];
                for (int c = 0; c < 3; c++) {
                    int w = tris[3 * t + c];
                    if (dist[w] < 0) { dist[w] = dist[v] + 1; queue.add(w); }
                }
            }
        }
        Arrays.fill(var, -1);
        int n = 0;
        for (int v = 0; v < vertexCount; v++) if (dist[v] >= 0 && !pinned[v]) var[v] = n++;
        int[] free = new int[n];
        for (int v = 0; v < vertexCount; v++) if (var[v] >= 0) free[var[v]] = v;
        return free;
    }

    /** The free vertices split into parts connected through triangles, each in increasing vertex order. */
    List<int[]> components(int[] freeVerts, int[] var) {
        int[] comp = new int[freeVerts.length];
        Arrays.fill(comp, -1);
        List<int[]> parts = new ArrayList<>();
        int[] stack = new int[freeVerts.length];
        for (int s0 = 0; s0 < freeVerts.length; s0++) {
            if (comp[s0] >= 0) continue;
            int id = parts.size(), top = 0, n = 0;
            comp[s0] = id;
            stack[top++] = s0;
            List<Integer> members = new ArrayList<>();
            while (top > 0) {
                int k = stack[--top];
                members.add(freeVerts[k]);
                int v = freeVerts[k];
                for (int q = vtStart[v]; q < vtStart[v + 1]; q++) {
                    int t = vt[q];
                    for (int c = 0; c < 3; c++) {
                        int j = var[tris[3 * t + c]];
                        if (j >= 0 && comp[j] < 0) { comp[j] = id; stack[top++] = j; }
                    }
                }
            }
            int[] part = members.stream().mapToInt(Integer::intValue).sorted().toArray();
            parts.add(part);
        }
        return parts;
    }

    /** Triangles with at least one of the given vertices, #F by 3, in increasing triangle order. */
    int[] zoneTriangles(int[] freeVerts) {
        boolean[] in = new boolean[tris.length / 3];
        for (int v : freeVerts) for (int k = vtStart[v]; k < vtStart[v + 1]; k++) in[vt[k]] = true;
        int n = 0;
        for (boolean b : in) if (b) n++;
        int[] out = new int[3 * n];
        int w = 0;
        for (int t = 0; t < in.length; t++) if (in[t]) { out[w++] = tris[3 * t]; out[w++] = tris[3 * t + 1]; out[w++] = tris[3 * t + 2]; }
        return out;
    }
}
