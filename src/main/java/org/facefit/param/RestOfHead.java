package org.facefit.param;

import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * The UVs of {@link HeadExtension} for the triangles outside the face region, split into
 * {@link #precompute} (the outside region, its face-border and neck loops, one factorization) and
 * {@link #solve} (constrained values from the current face UVs, two back-substitutions), so a moved
 * texture point re-extends without refactoring. Same construction as {@link HeadExtension#extend}:
 * face border fixed at its UVs, the neck on a circle around the face by chord length, solved in the
 * plane inverted in a circle about the face centre.
 */
public final class RestOfHead {
    private final MeshRegion outside;
    private final int[] border;      // the first shared loop (UV centre, radius, scale)
    private final int[] borderAll;   // all shared loops' vertices, in order
    private final int[] neck;        // may be null
    private final double neckDistance; // mean 3D distance of the neck from the border
    private final double[] neckT;
    private final int neckNearest;
    private final double borderLength;
    private final int[] outsideOnly; // outside vertices not in the face region
    private final Parameterizer par;
    private final double[] cval;
    private final double[] ext;

    private RestOfHead(MeshRegion outside, int[] border, int[] borderAll, int[] neck, double neckDistance, double[] neckT,
                       int neckNearest, double borderLength, int[] outsideOnly, Parameterizer par, int vertexCount) {
        this.outside = outside;
        this.border = border;
        this.borderAll = borderAll;
        this.neck = neck;
        this.neckDistance = neckDistance;
        this.neckT = neckT;
        this.neckNearest = neckNearest;
        this.borderLength = borderLength;
        this.outsideOnly = outsideOnly;
        this.par = par;
        this.cval = new double[2 * (borderAll.length + (neck == null ? 0 : neck.length))];
        this.ext = new double[2 * vertexCount];
    }

    /** Null when every triangle is in the region (nothing to extend). */
    public static RestOfHead precompute(Mesh mesh, MeshRegion region, Parameterizer.OrderingKind ordering) {
        double[] p = mesh.positions();
        boolean[] inRegionTri = new boolean[mesh.triangleCount()];
        for (int t : region.triangleIds()) inRegionTri[t] = true;
        int count = 0;
        for (boolean b : inRegionTri) if (!b) count++;
        if (count == 0) return null;
        int[] rest = new int[count];
        for (int t = 0, w = 0; t < inRegionTri.length; t++) if (!inRegionTri[t]) rest[w++] = t;
        MeshRegion outside = MeshRegion.of(mesh, rest);
        List<int[]> shared = new ArrayList<>();
        int[] neck = null;
        double neckLen = -1;
        for (int[] loop : outside.boundaryLoops()) {
            boolean all = true;
            for (int v : loop) all &= region.contains(v);
            if (all) shared.add(loop);
            else {
                double len = BoundaryMapping.loopLength(p, loop);
                if (len > neckLen) { neckLen = len; neck = loop; }
            }
        }
        if (shared.isEmpty()) throw new IllegalArgumentException("the face region shares no boundary loop with the rest of the mesh");
        int[] b = shared.get(0);
        int n = 0;
        for (int[] l : shared) n += l.length;
        int[] borderAll = new int[n];
        int w = 0;
        for (int[] l : shared) for (int v : l) borderAll[w++] = v;
        double dist = 0;
        int nearest = 0;
        double[] t = null;
        if (neck != null) {
            double best = Double.POSITIVE_INFINITY;
            for (int k = 0; k < neck.length; k++) {
                double dmin = Double.POSITIVE_INFINITY;
                for (int v : b) dmin = Math.min(dmin, d(p, neck[k], v));
                dist += dmin / neck.length;
                double d0 = d(p, neck[k], b[0]);
                if (d0 < best) { best = d0; nearest = k; }
            }
            t = BoundaryMapping.chordParameters(p, neck);
        }
        int[] constrained = new int[n + (neck == null ? 0 : neck.length)];
        System.arraycopy(borderAll, 0, constrained, 0, n);
        if (neck != null) System.arraycopy(neck, 0, constrained, n, neck.length);
        Parameterizer par = new Parameterizer(ordering);
        par.precompute(p, outside, constrained);
        int[] ov = outside.vertices();
        int k = 0;
        for (int v : ov) if (!region.contains(v)) k++;
        int[] only = new int[k];
        k = 0;
        for (int v : ov) if (!region.contains(v)) only[k++] = v;
        return new RestOfHead(outside, b, borderAll, neck, dist, t, nearest, BoundaryMapping.loopLength(p, b), only, par,
                mesh.vertexCount());
    }

    private static double d(double[] p, int a, int b) {
        return Math.sqrt(sq(p[3 * a] - p[3 * b]) + sq(p[3 * a + 1] - p[3 * b + 1]) + sq(p[3 * a + 2] - p[3 * b + 2]));
    }

    private static double sq(double x) { return x * x; }

    /** Writes the UVs of the vertices outside the region into {@code uv} (#V by 2), from the region's UVs in it. */
    public void solve(double[] uv) {
        int[] b = border;
        double cu = 0, cv = 0;
        for (int v : b) { cu += uv[2 * v]; cv += uv[2 * v + 1]; }
        cu /= b.length;
        cv /= b.length;
        double uvLen = 0, rMax = 0;
        for (int k = 0; k < b.length; k++) {
            int v = b[k], w = b[(k + 1) % b.length];
            uvLen += Math.hypot(uv[2 * v] - uv[2 * w], uv[2 * v + 1] - uv[2 * w + 1]);
            rMax = Math.max(rMax, Math.hypot(uv[2 * v] - cu, uv[2 * v + 1] - cv));
        }
        int w = 0;
        for (int v : borderAll) { cval[w++] = uv[2 * v]; cval[w++] = uv[2 * v + 1]; }
        if (neck != null) {
            double scale = uvLen / borderLength;
            double radius = rMax + scale * neckDistance;
            double area2 = 0;
            for (int k = 0; k < b.length; k++) {
                int v = b[k], q = b[(k + 1) % b.length];
                area2 += uv[2 * v] * uv[2 * q + 1] - uv[2 * q] * uv[2 * v + 1];
            }
            double sense = area2 < 0 ? 1 : -1;
            double a0 = Math.atan2(uv[2 * b[0] + 1] - cv, uv[2 * b[0]] - cu);
            for (int k = 0; k < neck.length; k++) {
                double a = a0 + sense * 2 * Math.PI * (neckT[k] - neckT[neckNearest]);
                cval[w++] = cu + radius * Math.cos(a);
                cval[w++] = cv + radius * Math.sin(a);
            }
        }
        for (int k = 0; k < cval.length / 2; k++) invert(cval, k, cu, cv, rMax);
        par.solve(cval, ext);
        for (int v : outsideOnly) {
            invert(ext, v, cu, cv, rMax);
            uv[2 * v] = ext[2 * v];
            uv[2 * v + 1] = ext[2 * v + 1];
        }
    }

    private static void invert(double[] xy, int k, double cu, double cv, double r) {
        double dx = xy[2 * k] - cu, dy = xy[2 * k + 1] - cv;
        double q = r * r / (dx * dx + dy * dy);
        xy[2 * k] = cu + dx * q;
        xy[2 * k + 1] = cv + dy * q;
    }

    /** New positions during a drag (iterative re-solve until {@link #commit}). */
    public void updateGeometry(double[] positions) { par.updateGeometry(positions); }

    public void commit() { par.commit(); }

    public MeshRegion outside() { return outside; }
}
