package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

import static org.facefit.mesh.MeshTopology.prefix;

/** The boundary loops of a {@link MeshTopology}: the chains of edges with exactly one triangle. */
final class BoundaryTrace {
    private BoundaryTrace() {
    }

    /**
     * Follows boundary edges (those with one triangle), starting each loop in the direction of the
     * triangle that owns its first edge, so a loop runs the same way as the surface's orientation
     * (where that is consistent). Each loop starts at its smallest vertex id.
     */
    static List<int[]> loops(int[] triangles, int vertexCount, MeshEdges edges) {
        int[] edgeA = edges.edgeA, edgeB = edges.edgeB, edgeTriCount = edges.edgeTriCount;
        int[] edgeCornerStart = edges.edgeCornerStart, edgeCorners = edges.edgeCorners;
        int e = edgeA.length;
        int[] bdeg = new int[vertexCount];
        for (int i = 0; i < e; i++) if (edgeTriCount[i] == 1) { bdeg[edgeA[i]]++; bdeg[edgeB[i]]++; }
        int[] bStart = prefix(bdeg, vertexCount);
        int[] bEdges = new int[bStart[vertexCount]];
        int[] fill = Arrays.copyOf(bStart, vertexCount);
        for (int i = 0; i < e; i++) if (edgeTriCount[i] == 1) { bEdges[fill[edgeA[i]]++] = i; bEdges[fill[edgeB[i]]++] = i; }
        boolean[] used = new boolean[e];
        List<int[]> loops = new ArrayList<>();
        int[] buf = new int[16];
        for (int s = 0; s < e; s++) {
            if (edgeTriCount[s] != 1 || used[s]) continue;
            int c = edgeCorners[edgeCornerStart[s]];
            int from = triangles[c], cur = triangles[3 * (c / 3) + (c % 3 + 1) % 3];
            used[s] = true;
            int n = 0;
            buf[n++] = from;
            while (cur != from) {
                if (n == buf.length) buf = Arrays.copyOf(buf, n * 2);
                buf[n++] = cur;
                int nextEdge = -1;
                for (int k = bStart[cur]; k < bStart[cur + 1]; k++) {
                    if (!used[bEdges[k]]) { nextEdge = bEdges[k]; break; }
                }
                if (nextEdge < 0) break;
                used[nextEdge] = true;
                cur = edgeA[nextEdge] == cur ? edgeB[nextEdge] : edgeA[nextEdge];
            }
            int min = 0;
            for (int i = 1; i < n; i++) if (buf[i] < buf[min]) min = i;
            int[] loop = new int[n];
            for (int i = 0; i < n; i++) loop[i] = buf[(min + i) % n];
            loops.add(loop);
        }
        loops.sort((x, y) -> x.length != y.length ? Integer.compare(y.length, x.length) : Integer.compare(x[0], y[0]));
        return List.copyOf(loops);
    }
}
