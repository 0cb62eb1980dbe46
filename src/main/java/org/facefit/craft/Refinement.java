package org.facefit.craft;

import org.facefit.mesh.MeshTopology;

/**
 * A face midpoint-subdivided from a coarse one ({@link CraftFace#subdivided}): vertex ids of the
 * coarse face kept, vertex V + e of each level on edge e of the level below. Pulls on the fine face
 * are solved on the coarse face and carried up by linear interpolation of the displacement
 * ({@link #prolong}): each new vertex moves by the mean of its edge's two ends. Because midpoint
 * subdivision samples the same triangles, the fine face is then exactly the subdivided crafted
 * coarse face plus whatever offsets the fine vertices had before the pull (multiresolution editing,
 * after Zorin et al. 1997 and Botsch &amp; Kobbelt 2004: edit the coarse level, keep the fine detail).
 * The coarse level is the reference topology, so the face space's modes work on the fine face too,
 * and a drag costs what it costs on the coarse face plus one pass over the fine vertices.
 */
public final class Refinement {
    private final CraftFace coarse, fine;
    private final int[][] endA, endB;   // per level: the two ends of each new vertex's edge
    private final int[] levelStart;     // vertex count before each level

    Refinement(CraftFace coarse, CraftFace fine, int[][] endA, int[][] endB, int[] levelStart) {
        this.coarse = coarse;
        this.fine = fine;
        this.endA = endA;
        this.endB = endB;
        this.levelStart = levelStart;
    }

    /** Subdivides {@code coarse} {@code levels} times. */
    public static Refinement of(CraftFace coarse, int levels) {
        int[][] a = new int[levels][], b = new int[levels][];
        int[] start = new int[levels];
        CraftFace f = coarse;
        for (int l = 0; l < levels; l++) {
            MeshTopology t = f.topology();
            start[l] = f.mesh().vertexCount();
            a[l] = new int[t.edgeCount()];
            b[l] = new int[t.edgeCount()];
            for (int e = 0; e < t.edgeCount(); e++) {
                a[l][e] = t.edgeA(e);
                b[l][e] = t.edgeB(e);
            }
            f = CraftFace.subdivideOnce(f);
        }
        return new Refinement(coarse, f, a, b, start);
    }

    /** The coarse face (its mesh's positions are not kept in step with the fine one). */
    public CraftFace coarse() { return coarse; }

    /** The fine face. */
    public CraftFace fine() { return fine; }

    /** The coarse positions of a fine face: its first V₀ vertices. */
    public double[] restrict(double[] finePositions) {
        return java.util.Arrays.copyOf(finePositions, 3 * coarse.mesh().vertexCount());
    }

    /** Adds the coarse displacement {@code after − before}, carried to every fine vertex, to {@code finePositions}. */
    public void prolong(double[] coarseBefore, double[] coarseAfter, double[] finePositions) {
        double[] d = new double[finePositions.length];
        for (int i = 0; i < coarseBefore.length; i++) d[i] = coarseAfter[i] - coarseBefore[i];
        for (int l = 0; l < endA.length; l++) {
            int s = levelStart[l];
            int[] a = endA[l], b = endB[l];
            for (int e = 0; e < a.length; e++) {
                int v = s + e;
                for (int c = 0; c < 3; c++) d[3 * v + c] = 0.5 * (d[3 * a[e] + c] + d[3 * b[e] + c]);
            }
        }
        for (int i = 0; i < d.length; i++) finePositions[i] += d[i];
    }

    /** The coarse vertex a fine vertex follows most: itself, or the first end of its edge, down the levels. */
    public int coarseVertex(int fineVertex) {
        int v = fineVertex;
        for (int l = endA.length - 1; l >= 0; l--) if (v >= levelStart[l]) v = endA[l][v - levelStart[l]];
        return v;
    }
}
