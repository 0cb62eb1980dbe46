package org.facefit.craft;

import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.Subdivision;

/**
 * The face a craft session edits: a mesh with its topology, the eight contour curves as vertex
 * chains and the anthropometric landmarks. {@link #of} takes the reference face (the standard face
 * of the paper's §3, in the face space's topology); {@link #subdivided} a finer sampling of it
 * (midpoint subdivision: the same surface, vertex ids of the reference kept, curves refined through
 * the new edge vertices), which has no face space and so crafts in {@link PullMode#NONE} only.
 */
public record CraftFace(Mesh mesh, MeshTopology topology, EnumMap<ContourCurve, int[]> curves, Map<String, Integer> landmarks) {
    public CraftFace {
        curves = new EnumMap<>(curves);
        landmarks = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(landmarks));
    }

    /** The reference face on a copy of its mesh. */
    public static CraftFace of(ReferenceModel ref) {
        Mesh m = ref.mesh().copy();
        EnumMap<ContourCurve, int[]> cs = new EnumMap<>(ContourCurve.class);
        for (ContourCurve c : ContourCurve.values()) cs.put(c, ref.curve(c));
        return new CraftFace(m, MeshTopology.of(m), cs, ref.landmarks());
    }

    /**
     * The reference face midpoint-subdivided {@code levels} times (3,260 → ~13k → ~51k vertices), its
     * curves refined through the new edge vertices; pulls on it are solved directly on all its
     * vertices. {@link Refinement#of} gives the same face with the coarse level kept for solving.
     */
    public static CraftFace subdivided(ReferenceModel ref, int levels) {
        CraftFace f = of(ref);
        for (int l = 0; l < levels; l++) f = subdivideOnce(f);
        return f;
    }

    /** One level of midpoint subdivision. */
    static CraftFace subdivideOnce(CraftFace f) {
        Mesh fine = Subdivision.midpoint(f.mesh, 1);
        EnumMap<ContourCurve, int[]> cs = new EnumMap<>(ContourCurve.class);
        for (ContourCurve c : ContourCurve.values()) cs.put(c, refine(f.curves.get(c), c.closed(), f.topology, f.mesh.vertexCount()));
        return new CraftFace(fine, MeshTopology.of(fine), cs, f.landmarks);
    }

    /** Inserts the edge vertex V + e between consecutive chain vertices joined by edge e. */
    private static int[] refine(int[] chain, boolean closed, MeshTopology topo, int coarseCount) {
        int n = chain.length, links = closed ? n : n - 1;
        int[] out = new int[n + links];
        int k = 0;
        for (int i = 0; i < n; i++) {
            out[k++] = chain[i];
            if (i < links) {
                int e = edge(topo, chain[i], chain[(i + 1) % n]);
                if (e >= 0) out[k++] = coarseCount + e;
            }
        }
        return java.util.Arrays.copyOf(out, k);
    }

    private static int edge(MeshTopology topo, int a, int b) {
        for (int j = 0; j < topo.degree(a); j++) if (topo.neighbor(a, j) == b) return topo.neighborEdge(a, j);
        return -1;
    }

    /** A curve's chain (a copy). */
    public int[] curve(ContourCurve c) { return curves.get(c).clone(); }
}
