package org.facefit.mesh;

import java.util.Arrays;

import static org.facefit.mesh.MeshTopology.nextCorner;
import static org.facefit.mesh.MeshTopology.prefix;

/**
 * The undirected edges of #F by 3 triangles, numbered in order of first appearance, with the corners
 * (half-edges) on each edge in compressed rows. Built with primitive arrays in O(#F + #V): half-edges
 * are bucketed by their smaller vertex (a counting sort), then deduplicated per bucket with a marker
 * array — sequential passes instead of a hash table's random probes, which matters at millions of
 * triangles. Degenerate triangles (a repeated vertex) have no edges.
 */
final class MeshEdges {
    /** Per edge: the smaller and the larger vertex id, and the number of triangles on it. */
    final int[] edgeA, edgeB, edgeTriCount;
    /** Edge → the corners (half-edges) on it, compressed rows. */
    final int[] edgeCornerStart, edgeCorners;

    /**
     * @param triangleEdges filled per triangle corner c with the edge from corner c to corner c+1, or -1
     *                      for a degenerate triangle (length of {@code triangles})
     * @throws IllegalArgumentException if a triangle refers to a vertex outside 0..vertexCount-1
     */
    MeshEdges(int[] triangles, int vertexCount, int[] triangleEdges) {
        int f = triangles.length / 3;
        int[] loCount = new int[vertexCount];
        for (int t = 0; t < f; t++) {
            int v0 = triangles[3 * t], v1 = triangles[3 * t + 1], v2 = triangles[3 * t + 2];
            if (v0 < 0 || v1 < 0 || v2 < 0 || v0 >= vertexCount || v1 >= vertexCount || v2 >= vertexCount) {
                throw new IllegalArgumentException("triangle " + t + " refers to a vertex outside 0.." + (vertexCount - 1));
            }
            if (v0 == v1 || v1 == v2 || v0 == v2) {
                triangleEdges[3 * t] = triangleEdges[3 * t + 1] = triangleEdges[3 * t + 2] = -1;
                continue;
            }
            loCount[Math.min(v0, v1)]++;
            loCount[Math.min(v1, v2)]++;
            loCount[Math.min(v2, v0)]++;
        }
        int[] loStart = prefix(loCount, vertexCount);
        int[] bucket = new int[loStart[vertexCount]];
        int[] loFill = Arrays.copyOf(loStart, vertexCount);
        for (int c = 0; c < triangles.length; c++) {
            if (triangleEdges[c] < 0) continue;
            bucket[loFill[Math.min(triangles[c], triangles[nextCorner(c)])]++] = c;
        }
        loFill = null;
        int[] markLo = new int[vertexCount], markId = new int[vertexCount];
        Arrays.fill(markLo, -1);
        int[] tmp = triangleEdges; // temporary ids first, final ids below
        int te = 0;
        for (int lo = 0; lo < vertexCount; lo++) {
            for (int k = loStart[lo]; k < loStart[lo + 1]; k++) {
                int c = bucket[k];
                int hi = Math.max(triangles[c], triangles[nextCorner(c)]);
                if (markLo[hi] != lo) {
                    markLo[hi] = lo;
                    markId[hi] = te++;
                }
                tmp[c] = markId[hi];
            }
        }
        bucket = null;
        markLo = null;
        markId = null;
        int[] finalId = new int[te];
        Arrays.fill(finalId, -1);
        int[] a = new int[te], b = new int[te], tc = new int[te];
        int e = 0;
        for (int c = 0; c < triangles.length; c++) {
            int id = tmp[c];
            if (id < 0) continue;
            int fid = finalId[id];
            if (fid < 0) {
                fid = finalId[id] = e++;
                int u = triangles[c], w = triangles[nextCorner(c)];
                a[fid] = Math.min(u, w);
                b[fid] = Math.max(u, w);
            }
            tc[fid]++;
            triangleEdges[c] = fid;
        }
        edgeA = a;
        edgeB = b;
        edgeTriCount = tc;
        edgeCornerStart = prefix(edgeTriCount, e);
        edgeCorners = new int[edgeCornerStart[e]];
        int[] efill = Arrays.copyOf(edgeCornerStart, e);
        for (int c = 0; c < triangles.length; c++) {
            int id = triangleEdges[c];
            if (id >= 0) edgeCorners[efill[id]++] = c;
        }
    }
}
