package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Checks a mesh for what breaks the algorithms downstream (parameterization needs a manifold disc
 * with consistent orientation, Laplacian deformation needs non-degenerate triangles):
 * non-finite coordinates, non-manifold edges and vertices, unreferenced vertices, degenerate,
 * zero-area and duplicate triangles, inconsistent orientation. Reads the mesh, changes nothing;
 * {@link MeshRepair} fixes what is safe to fix.
 */
public final class MeshValidation {
    /**
     * Default zero-area tolerance, relative to the squared bounding-box diagonal: a triangle is
     * "zero-area" below 1e-14 · diagonal², far under any triangle a scanner or modeller produces
     * (the head's smallest triangle has 4e-7 of its diagonal²) yet above round-off of collinear points.
     */
    public static final double DEFAULT_RELATIVE_AREA_TOLERANCE = 1e-14;
    /** The largest coordinate magnitude accepted: 10^9 (a kilometre in micrometres). */
    public static final double MAX_COORDINATE = 1e9;

    private MeshValidation() {
    }

    public static ValidationReport validate(Mesh mesh) {
        return validate(mesh, MeshTopology.of(mesh), DEFAULT_RELATIVE_AREA_TOLERANCE);
    }

    /**
     * @param topo the mesh's topology (built once and shared)
     * @param relativeAreaTolerance see {@link #DEFAULT_RELATIVE_AREA_TOLERANCE}
     */
    public static ValidationReport validate(Mesh mesh, MeshTopology topo, double relativeAreaTolerance) {
        double[] x = mesh.positions();
        int[] tri = mesh.triangles();
        int nv = mesh.vertexCount(), nf = mesh.triangleCount();
        List<ValidationReport.Problem> problems = new ArrayList<>();

        boolean[] nonFinite = nonFiniteVertices(x);
        Collector c = new Collector();
        for (int v = 0; v < nv; v++) if (nonFinite[v]) c.add(v);
        c.report(ValidationReport.Kind.NON_FINITE_COORDINATES, problems);

        c = new Collector();
        for (int v = 0; v < nv; v++) if (!nonFinite[v] && absurd(x, v) >= 0) c.add(v);
        c.report(ValidationReport.Kind.ABSURD_COORDINATES, problems);

        c = new Collector();
        for (int e = 0; e < topo.edgeCount(); e++) if (topo.edgeTriangleCount(e) > 2) c.add(e);
        c.report(ValidationReport.Kind.NON_MANIFOLD_EDGES, problems);

        c = new Collector();
        for (int v = 0; v < nv; v++) {
            if (topo.fanCount(v) <= 1) continue;
            boolean onNonManifoldEdge = false;
            for (int k = 0; k < topo.degree(v); k++) if (topo.edgeTriangleCount(topo.neighborEdge(v, k)) > 2) onNonManifoldEdge = true;
            if (!onNonManifoldEdge) c.add(v);
        }
        c.report(ValidationReport.Kind.NON_MANIFOLD_VERTICES, problems);

        boolean[] referenced = new boolean[nv];
        for (int v : tri) referenced[v] = true;
        c = new Collector();
        for (int v = 0; v < nv; v++) if (!referenced[v]) c.add(v);
        c.report(ValidationReport.Kind.UNREFERENCED_VERTICES, problems);

        c = new Collector();
        for (int t = 0; t < nf; t++) if (topo.isDegenerate(t)) c.add(t);
        c.report(ValidationReport.Kind.DEGENERATE_TRIANGLES, problems);

        boolean[] zero = zeroAreaTriangles(mesh, topo, nonFinite, relativeAreaTolerance);
        c = new Collector();
        for (int t = 0; t < nf; t++) if (zero[t]) c.add(t);
        c.report(ValidationReport.Kind.ZERO_AREA_TRIANGLES, problems);

        boolean[] dup = duplicateTriangles(tri, topo);
        c = new Collector();
        for (int t = 0; t < nf; t++) if (dup[t]) c.add(t);
        c.report(ValidationReport.Kind.DUPLICATE_TRIANGLES, problems);

        c = new Collector();
        for (int e = 0; e < topo.edgeCount(); e++) {
            if (topo.edgeTriangleCount(e) != 2) continue;
            int c0 = topo.edgeCorner(e, 0), c1 = topo.edgeCorner(e, 1);
            if (tri[c0] == tri[c1]) c.add(e);
        }
        c.report(ValidationReport.Kind.INCONSISTENT_ORIENTATION, problems);

        List<int[]> loops = topo.boundaryLoops();
        int[] lengths = new int[loops.size()];
        for (int i = 0; i < lengths.length; i++) lengths[i] = loops.get(i).length;
        int components = ConnectedComponents.ofTriangles(topo).count();
        return new ValidationReport(nv, nf, topo.edgeCount(), components, lengths, problems, relativeAreaTolerance);
    }

    /**
     * The index (0, 1, 2) of the first coordinate of vertex {@code v} beyond ±{@link #MAX_COORDINATE},
     * or -1. Finite coordinates that large make squared lengths and areas overflow or swamp every
     * other vertex's precision: no head is measured in such units.
     */
    public static int absurd(double[] x, int v) {
        for (int k = 0; k < 3; k++) if (Math.abs(x[3 * v + k]) > MAX_COORDINATE) return k;
        return -1;
    }

    /**
     * The first vertex with a NaN, infinite or absurd ({@link #absurd}) coordinate, or -1: such a
     * mesh cannot be mapped, rendered or fitted.
     */
    public static int firstUnusableVertex(Mesh mesh) {
        double[] x = mesh.positions();
        for (int v = 0; v < mesh.vertexCount(); v++) {
            if (!Double.isFinite(x[3 * v]) || !Double.isFinite(x[3 * v + 1]) || !Double.isFinite(x[3 * v + 2]) || absurd(x, v) >= 0) return v;
        }
        return -1;
    }

    static boolean[] nonFiniteVertices(double[] x) {
        boolean[] bad = new boolean[x.length / 3];
        for (int i = 0; i < x.length; i++) if (!Double.isFinite(x[i])) bad[i / 3] = true;
        return bad;
    }

    /**
     * Non-degenerate triangles with finite corners whose area is at most {@code tol · diagonal²}
     * (diagonal of the finite vertices' bounding box).
     */
    static boolean[] zeroAreaTriangles(Mesh mesh, MeshTopology topo, boolean[] nonFinite, double tol) {
        double d = Bounds.of(mesh).diagonal();
        double limit = Double.isFinite(d) ? tol * d * d : 0;
        int[] tri = mesh.triangles();
        boolean[] zero = new boolean[mesh.triangleCount()];
        for (int t = 0; t < zero.length; t++) {
            if (topo.isDegenerate(t)) continue;
            if (nonFinite[tri[3 * t]] || nonFinite[tri[3 * t + 1]] || nonFinite[tri[3 * t + 2]]) continue;
            zero[t] = TriangleGeometry.area(mesh.positions(), tri, t) <= limit;
        }
        return zero;
    }

    /**
     * Marks triangles whose vertex set (in any order or orientation) equals that of an earlier
     * triangle. Two such triangles share all three edges, so it suffices to compare third vertices
     * among the few triangles of each triangle's first edge. Degenerate triangles are skipped
     * (reported as degenerate).
     */
    static boolean[] duplicateTriangles(int[] tri, MeshTopology topo) {
        int nf = tri.length / 3;
        boolean[] dup = new boolean[nf];
        for (int t = 0; t < nf; t++) {
            int e = topo.triangleEdge(t, 0);
            if (e < 0 || topo.edgeTriangleCount(e) < 2) continue;
            int third = tri[3 * t + 2];
            for (int k = 0; k < topo.edgeTriangleCount(e); k++) {
                int c = topo.edgeCorner(e, k);
                int u = c / 3;
                if (u >= t) break; // corners of an edge are listed in triangle order
                if (tri[MeshTopology.prevCorner(c)] == third) {
                    dup[t] = true;
                    break;
                }
            }
        }
        return dup;
    }

    /** Counts elements and keeps the first {@link ValidationReport#MAX_IDS}. */
    private static final class Collector {
        int count;
        final int[] ids = new int[ValidationReport.MAX_IDS];

        void add(int id) {
            if (count < ids.length) ids[count] = id;
            count++;
        }

        void report(ValidationReport.Kind kind, List<ValidationReport.Problem> out) {
            if (count > 0) out.add(new ValidationReport.Problem(kind, count, Arrays.copyOf(ids, Math.min(count, ids.length))));
        }
    }
}
