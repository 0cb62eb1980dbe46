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
 * or between the lids (iris, sclera); the tube shows the photo's lip or lid margin. The new
 * triangles continue the head's orientation (each loop edge a→b of a head triangle appears as b→a), so
 * their front faces are the ones seen through the opening (the renderer culls back faces).
 *
 * <p>{@link #plan} fixes the loops and the caps' triangles once for a head and its face region;
 * {@link Plan#update} then places the caps from the head's current positions and UVs (a few hundred
 * vertices), so the caps follow a template drag as the head deforms and remaps.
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
        Plan p = plan(head, inFace);
        Mesh out = p.newMesh();
        p.update(head.positions(), uv, out);
        return new Result(out, p.openings(), p.addedTriangles());
    }

    /** Per vertex of {@code head}: whether one of {@code regionTriangles} (the mapped face region) uses it. */
    public static boolean[] faceVertices(Mesh head, int[] regionTriangles) {
        int[] tris = head.triangles();
        boolean[] in = new boolean[head.vertexCount()];
        for (int t : regionTriangles) for (int c = 0; c < 3; c++) in[tris[3 * t + c]] = true;
        return in;
    }

    /** The loops of {@code head} to cap (those wholly in {@code inFace}) and their caps' triangles, at its current shape. */
    public static Plan plan(Mesh head, boolean[] inFace) {
        int nv = head.vertexCount();
        if (inFace.length != nv) throw new IllegalArgumentException("inFace has " + inFace.length + " vertices, the mesh " + nv);
        MeshTopology topo = MeshTopology.of(head);
        List<int[]> loops = new ArrayList<>();
        for (int[] loop : topo.boundaryLoops()) {
            boolean all = loop.length >= 3;
            for (int v : loop) all &= inFace[v];
            if (all) loops.add(runsWithHead(head.triangles(), loop) ? loop : reversed(loop));
        }
        int added = 0;
        for (int[] l : loops) added += l.length + 1;
        double[] pos = Arrays.copyOf(head.positions(), 3 * (nv + added));
        List<int[]> extra = new ArrayList<>();
        int[] firstBack = new int[loops.size()], centres = new int[loops.size()];
        int next = nv;
        for (int li = 0; li < loops.size(); li++) {
            int[] loop = loops.get(li);
            firstBack[li] = next;
            int[] back = new int[loop.length];
            for (int k = 0; k < loop.length; k++) {
                back[k] = next++;
                System.arraycopy(pos, 3 * loop[k], pos, 3 * back[k], 3);
            }
            int[] tube = new int[6 * loop.length];
            for (int k = 0; k < loop.length; k++) {
                int a = loop[k], b = loop[(k + 1) % loop.length], a2 = back[k], b2 = back[(k + 1) % loop.length];
                System.arraycopy(new int[] {b, a, a2, b, a2, b2}, 0, tube, 6 * k, 6);
            }
            extra.add(tube);
            centres[li] = -1;
            try {
                extra.add(HoleTriangulation.fill(pos, back));
            } catch (IllegalArgumentException notSimple) {
                centres[li] = next++;
                extra.add(fan(back, centres[li]));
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
        return new Plan(nv, next, loops, firstBack, centres, tris, (total - head.triangles().length) / 3);
    }

    /**
     * The caps of one head: its capped loops (each oriented with the head), and the triangles of the
     * head with its caps. Immutable; {@link #update} is safe from any thread that owns the output mesh.
     */
    public static final class Plan {
        private final int headVertices;
        private final int vertices;
        private final List<int[]> loops;
        private final int[] firstBack;
        /** Per loop: its back cap's centroid vertex (a fan), or -1 (ear clipping needs none). */
        private final int[] centres;
        private final int[] triangles;
        private final int[] headTriangles;
        private final int addedTriangles;

        private Plan(int headVertices, int vertices, List<int[]> loops, int[] firstBack, int[] centres, int[] triangles,
                     int addedTriangles) {
            this.headVertices = headVertices;
            this.vertices = vertices;
            this.loops = loops;
            this.firstBack = firstBack;
            this.centres = centres;
            this.triangles = triangles;
            this.headTriangles = Arrays.copyOf(triangles, triangles.length - 3 * addedTriangles);
            this.addedTriangles = addedTriangles;
        }

        /** Openings capped. */
        public int openings() { return loops.size(); }

        /** Triangles the caps add to the head. */
        public int addedTriangles() { return addedTriangles; }

        /** Vertices of the head the plan was made for. */
        public int headVertices() { return headVertices; }

        /** The capped loop {@code i} (head vertex ids, in the head's orientation); a copy. */
        public int[] loop(int i) { return loops.get(i).clone(); }

        /** The first triangle of the caps in {@link #newMesh()}: triangles from here on are the caps'. */
        public int firstCapTriangle() { return triangles.length / 3 - addedTriangles; }

        /** The triangles of the caps of loop {@code i} (tube and back cap), as vertex ids of the capped mesh; a copy. */
        public int[] capTriangles(int i) {
            int lo = firstBack[i], hi = i + 1 < loops.size() ? firstBack[i + 1] : Integer.MAX_VALUE;
            int count = 0;
            for (int t = 3 * firstCapTriangle(); t < triangles.length; t += 3) if (ofCap(t, lo, hi)) count++;
            int[] out = new int[3 * count];
            int w = 0;
            for (int t = 3 * firstCapTriangle(); t < triangles.length; t += 3) {
                if (ofCap(t, lo, hi)) {
                    System.arraycopy(triangles, t, out, w, 3);
                    w += 3;
                }
            }
            return out;
        }

        private boolean ofCap(int t, int lo, int hi) {
            for (int c = 0; c < 3; c++) if (triangles[t + c] >= lo && triangles[t + c] < hi) return true;
            return false;
        }

        /** A mesh of the capped head's size and triangles, positions and UVs zero until {@link #update}. */
        public Mesh newMesh() {
            Mesh m = Mesh.of(new double[3 * vertices], triangles.clone());
            m.setTexCoords(new double[2 * vertices], triangles.clone());
            return m;
        }

        /**
         * Writes the head's positions and per-vertex UVs and the caps placed from them into {@code out}
         * (a mesh from {@link #newMesh()}) and marks its positions and UVs changed.
         */
        public void update(double[] headPositions, double[] headUv, Mesh out) {
            int nv = headVertices;
            if (headPositions.length != 3 * nv || headUv.length != 2 * nv) {
                throw new IllegalArgumentException("the head has " + headPositions.length / 3 + " vertices and " + headUv.length / 2
                        + " UVs, the caps were planned for " + nv);
            }
            double[] pos = out.positions(), tex = out.texCoords();
            System.arraycopy(headPositions, 0, pos, 0, 3 * nv);
            System.arraycopy(headUv, 0, tex, 0, 2 * nv);
            double[] normals = VertexNormals.compute(headPositions, headTriangles, nv, null);
            for (int li = 0; li < loops.size(); li++) {
                int[] loop = loops.get(li);
                double[] n = meanNormal(normals, loop);
                double depth = DEPTH_FRACTION * extent(pos, loop);
                int b0 = firstBack[li], centre = centres[li];
                double[] sum = new double[5];
                for (int k = 0; k < loop.length; k++) {
                    int v = loop[k], b = b0 + k;
                    for (int c = 0; c < 3; c++) {
                        pos[3 * b + c] = pos[3 * v + c] - depth * n[c];
                        sum[c] += pos[3 * b + c] / loop.length;
                    }
                    for (int c = 0; c < 2; c++) {
                        tex[2 * b + c] = headUv[2 * v + c];
                        sum[3 + c] += headUv[2 * v + c] / loop.length;
                    }
                }
                if (centre >= 0) {
                    System.arraycopy(sum, 0, pos, 3 * centre, 3);
                    System.arraycopy(sum, 3, tex, 2 * centre, 2);
                }
            }
            out.markPositionsChanged();
            out.markTexCoordsChanged();
        }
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
