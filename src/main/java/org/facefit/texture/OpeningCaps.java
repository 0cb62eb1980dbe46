package org.facefit.texture;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.VertexNormals;
import org.facefit.param.HoleTriangulation;

/**
 * Recessed caps behind the openings of the face (the mouth and the eyes of the generic head): so that
 * a rendered or exported head shows the photo's teeth, inner lips, iris and sclera through its
 * openings instead of the scene behind the head (FaceFit paper §4.4: the eye and mouth templates
 * shape those openings; the photo inside the mapped contours is what the person shows there).
 *
 * <p>For each boundary loop of the mesh whose vertices all belong to the face region (its openings;
 * the neck cut is outside it) a tube runs from the loop back to a copy of it moved {@link #DEPTH_FRACTION}
 * of the loop's largest extent into the head (against the loop's mean vertex normal), and that copy
 * is closed by the loop's ear-clipping triangulation ({@link HoleTriangulation}), or by a fan to its
 * centroid when its projection is not a simple polygon. Every new vertex
 * takes the UV of the loop vertex it copies, so the back cap shows, piecewise linearly, the photo
 * inside the opening's texture contour: what the photo shows between the lips (teeth, a dark mouth)
 * or between the lids (iris, sclera); the tube shows the photo's lip or lid margin. Built from the
 * current positions and UVs, so after a template drag the caps follow the deformed openings. The new
 * triangles continue the head's orientation (each loop edge a→b of a head triangle appears as b→a), so
 * their front faces are the ones seen through the opening (the renderer culls back faces).
 */
public final class OpeningCaps {
    /** Depth of a cap behind its opening, as a fraction of the opening's largest extent. */
    public static final double DEPTH_FRACTION = 0.2;

    /** The head with its caps (a new mesh, per-vertex UVs) and the number of openings capped. */
    public record Result(Mesh mesh, int openings, int addedTriangles) {}

    private OpeningCaps() {
    }

    /**
     * The mesh with caps behind its openings.
     *
     * @param head        the head with per-vertex UVs ({@code #V by 2})
     * @param uv          #V by 2 UVs of the head's vertices
     * @param inFace      per vertex: whether it belongs to the mapped face region
     */
    public static Result build(Mesh head, double[] uv, boolean[] inFace) {
        int nv = head.vertexCount();
        if (uv.length != 2 * nv) throw new IllegalArgumentException("uv has " + uv.length / 2 + " vertices, the mesh " + nv);
        MeshTopology topo = MeshTopology.of(head);
        double[] normals = VertexNormals.compute(head);
        List<int[]> loops = new ArrayList<>();
        for (int[] loop : topo.boundaryLoops()) {
            boolean all = loop.length >= 3;
            for (int v : loop) all &= inFace[v];
            if (all) loops.add(runsWithHead(head.triangles(), loop) ? loop : reversed(loop));
        }
        int added = 0;
        for (int[] l : loops) added += l.length + 1;
        double[] pos = Arrays.copyOf(head.positions(), 3 * (nv + added));
        double[] tex = Arrays.copyOf(uv, 2 * (nv + added));
        List<int[]> extra = new ArrayList<>();
        int next = nv;
        for (int[] loop : loops) {
            double[] n = meanNormal(normals, loop);
            double depth = DEPTH_FRACTION * extent(pos, loop);
            int[] back = new int[loop.length];
            for (int k = 0; k < loop.length; k++) {
                int v = loop[k], b = next++;
                back[k] = b;
                for (int c = 0; c < 3; c++) pos[3 * b + c] = pos[3 * v + c] - depth * n[c];
                tex[2 * b] = uv[2 * v];
                tex[2 * b + 1] = uv[2 * v + 1];
            }
            int[] tube = new int[6 * loop.length];
            for (int k = 0; k < loop.length; k++) {
                int a = loop[k], b = loop[(k + 1) % loop.length], a2 = back[k], b2 = back[(k + 1) % loop.length];
                System.arraycopy(new int[] {b, a, a2, b, a2, b2}, 0, tube, 6 * k, 6);
            }
            extra.add(tube);
            int centre = next++;
            for (int v : back) {
                for (int c = 0; c < 3; c++) pos[3 * centre + c] += pos[3 * v + c] / back.length;
                for (int c = 0; c < 2; c++) tex[2 * centre + c] += tex[2 * v + c] / back.length;
            }
            try {
                extra.add(HoleTriangulation.fill(pos, back));
            } catch (IllegalArgumentException notSimple) {
                extra.add(fan(back, centre));
            }
        }
        int total = head.triangles().length;
        for (int[] t : extra) total += t.length;
        int[] tris = Arrays.copyOf(head.triangles(), total);
        int w = head.triangles().length;
        for (int[] t : extra) {
            System.arraycopy(t, 0, tris, w, t.length);
            w += t.length;
        }
        Mesh out = Mesh.of(pos, tris);
        out.setTexCoords(tex, null);
        return new Result(out, loops.size(), (total - head.triangles().length) / 3);
    }

    /**
     * A fan to the vertex {@code centre} (the loop's centroid, with the mean of its UVs) for a loop
     * whose projection onto its plane is not simple, where ear clipping has no ear.
     */
    private static int[] fan(int[] loop, int centre) {
        int[] t = new int[3 * loop.length];
        for (int k = 0; k < loop.length; k++) System.arraycopy(new int[] {loop[(k + 1) % loop.length], loop[k], centre}, 0, t, 3 * k, 3);
        return t;
    }

    /** Whether a head triangle has the directed edge loop[0] → loop[1]. */
    private static boolean runsWithHead(int[] tris, int[] loop) {
        for (int t = 0; t < tris.length; t += 3) {
            for (int j = 0; j < 3; j++) if (tris[t + j] == loop[0] && tris[t + (j + 1) % 3] == loop[1]) return true;
        }
        return false;
    }

    private static int[] reversed(int[] a) {
        int[] r = new int[a.length];
        for (int i = 0; i < a.length; i++) r[i] = a[a.length - 1 - i];
        return r;
    }

    private static double[] meanNormal(double[] normals, int[] loop) {
        double x = 0, y = 0, z = 0;
        for (int v : loop) {
            x += normals[3 * v];
            y += normals[3 * v + 1];
            z += normals[3 * v + 2];
        }
        double len = Math.sqrt(x * x + y * y + z * z);
        return len == 0 ? new double[] {0, 0, 1} : new double[] {x / len, y / len, z / len};
    }

    private static double extent(double[] pos, int[] loop) {
        double best = 0;
        for (int c = 0; c < 3; c++) {
            double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
            for (int v : loop) {
                lo = Math.min(lo, pos[3 * v + c]);
                hi = Math.max(hi, pos[3 * v + c]);
            }
            best = Math.max(best, hi - lo);
        }
        return best;
    }
}
