package org.facefit.correspond;

import java.util.ArrayDeque;
import java.util.BitSet;
import java.util.HashSet;
import java.util.Set;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;

/**
 * The triangles a closed vertex contour encloses: flood fill over triangle adjacency from a seed
 * triangle inside, never crossing an edge of the contour (nor the mesh boundary).
 *
 * <p>The contour is a closed chain of vertices in which consecutive vertices share a mesh edge, such
 * as {@link ContourPath#vertices()} of a closed path. Holes inside it (eye and mouth openings of the
 * head) stay holes: the region is the set of triangles reached.
 */
public final class ContourRegion {
    private ContourRegion() {
    }

    /**
     * The triangles reached from {@code seedTriangle} without crossing the contour.
     *
     * @throws IllegalArgumentException if consecutive contour vertices share no edge
     */
    public static BitSet enclosed(MeshTopology topology, int triangleCount, int[] loop, int seedTriangle) {
        Set<Integer> blocked = contourEdges(topology, loop);
        BitSet in = new BitSet(triangleCount);
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        in.set(seedTriangle);
        queue.add(seedTriangle);
        while (!queue.isEmpty()) {
            int t = queue.poll();
            for (int c = 0; c < 3; c++) {
                int e = topology.triangleEdge(t, c);
                if (blocked.contains(e)) continue;
                for (int k = 0; k < 2; k++) {
                    int u = topology.edgeTriangle(e, k);
                    if (u >= 0 && !in.get(u)) {
                        in.set(u);
                        queue.add(u);
                    }
                }
            }
        }
        return in;
    }

    /**
     * The region on the side of the contour where the mesh lies to the LEFT of the loop's direction
     * seen from outside — the inside of a counter-clockwise loop. The seed is the triangle that owns
     * the contour's first edge in the loop's own direction.
     */
    public static BitSet leftOf(Mesh mesh, MeshTopology topology, int[] loop) {
        int a = loop[0], b = loop[1 % loop.length];
        for (int t : topology.vertexTriangles(a)) {
            for (int c = 0; c < 3; c++) {
                if (mesh.vertex(t, c) == a && mesh.vertex(t, (c + 1) % 3) == b) {
                    return enclosed(topology, mesh.triangleCount(), loop, t);
                }
            }
        }
        throw new IllegalArgumentException("no triangle runs along contour edge " + a + "-" + b + " in the loop's direction");
    }

    /**
     * The region on the RIGHT of the loop's direction seen from outside: the inside of a clockwise
     * loop, such as the embedded head's contours (FACE_BORDER encloses the face this way).
     */
    public static BitSet rightOf(Mesh mesh, MeshTopology topology, int[] loop) {
        int[] reversed = new int[loop.length];
        for (int i = 0; i < loop.length; i++) reversed[i] = loop[loop.length - 1 - i];
        return leftOf(mesh, topology, reversed);
    }

    private static Set<Integer> contourEdges(MeshTopology topology, int[] loop) {
        Set<Integer> edges = new HashSet<>();
        for (int k = 0; k < loop.length; k++) {
            int a = loop[k], b = loop[(k + 1) % loop.length];
            if (a == b) continue;
            int e = topology.edgeBetween(a, b);
            if (e < 0) throw new IllegalArgumentException("contour vertices " + a + " and " + b + " share no mesh edge");
            edges.add(e);
        }
        return edges;
    }
}
