package org.facefit.param;

import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * UVs for the rest of the head, continuous with the mapped face region, so the whole head renders
 * sensibly: the texture around the face (hair, ears, background of the photo) wraps the sides and
 * back of the head.
 *
 * <p>The choice: the rest of the head (the triangles outside the region) is an annulus between the
 * face border and the neck opening; it is flattened by the same mean-value system as the face
 * ({@link Parameterizer}) with the face border fixed at its UVs (so the UVs are continuous across it)
 * and the neck loop on a circle around the face, by chord length, at a radius chosen so the band
 * has about the 3D distance from the face border to the neck at the face's UV scale; the neck
 * circle is turned so the neck vertex nearest the first border vertex has the same polar angle.
 * No cut is needed (unlike a cylindrical projection). Other openings outside the region are closed
 * by virtual vertices as in {@link Parameterizer}.
 *
 * <p>Averages of points on a convex inner loop fall inside it, so solved directly the band folds
 * into the face. It is therefore solved in the plane inverted in a circle about the face centre
 * (z ↦ c + r²(z − c)/|z − c|², an involution and a homeomorphism of the punctured plane): there
 * the face border is the outer loop and the neck a small hole, and the result is inverted back.
 * Still no embedding theorem for an annulus; measured on the embedded head in the tests.
 */
public final class HeadExtension {
    private HeadExtension() {}

    /** Inversion in the circle of radius r about (cu, cv), applied to point k of xy in place (an involution). */
    private static void invert(double[] xy, int k, double cu, double cv, double r) {
        double dx = xy[2 * k] - cu, dy = xy[2 * k + 1] - cv;
        double q = r * r / (dx * dx + dy * dy);
        xy[2 * k] = cu + dx * q;
        xy[2 * k + 1] = cv + dy * q;
    }

    /**
     * @param mesh   the head
     * @param region the mapped region (face)
     * @param uv     #V by 2 UVs, valid on the region's vertices
     * @return #V by 2 UVs: the given ones inside the region, the extension outside
     */
    public static double[] extend(Mesh mesh, MeshRegion region, double[] uv) {
        int n = mesh.vertexCount();
        double[] p = mesh.positions();
        double[] out = uv.clone();
        boolean[] inRegionTri = new boolean[mesh.triangleCount()];
        for (int t : region.triangleIds()) inRegionTri[t] = true;
        List<Integer> rest = new ArrayList<>();
        for (int t = 0; t < mesh.triangleCount(); t++) if (!inRegionTri[t]) rest.add(t);
        if (rest.isEmpty()) return out;
        MeshRegion outside = MeshRegion.of(mesh, rest.stream().mapToInt(Integer::intValue).toArray());
        List<int[]> border = new ArrayList<>();
        int[] neck = null;
        double neckLen = -1;
        for (int[] loop : outside.boundaryLoops()) {
            boolean shared = true;
            for (int v : loop) shared &= region.contains(v);
            if (shared) border.add(loop);
            else {
                double len = BoundaryMapping.loopLength(p, loop);
                if (len > neckLen) { neckLen = len; neck = loop; }
            }
        }
        if (border.isEmpty()) throw new IllegalArgumentException("the region shares no boundary loop with the rest of the mesh");
        // face UV centre, radius and scale (UV length per 3D length) along the border
        int[] b = border.get(0);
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
        double scale = uvLen / BoundaryMapping.loopLength(p, b);
        List<Integer> cList = new ArrayList<>();
        List<Double> cuv = new ArrayList<>();
        for (int[] loop : border) for (int v : loop) { cList.add(v); cuv.add(uv[2 * v]); cuv.add(uv[2 * v + 1]); }
        if (neck != null) {
            double dist = 0;
            int nearest = 0;
            double best = Double.POSITIVE_INFINITY;
            for (int k = 0; k < neck.length; k++) {
                double dmin = Double.POSITIVE_INFINITY;
                for (int v : b) dmin = Math.min(dmin, BoundaryMapping.dist(p, neck[k], v));
                dist += dmin / neck.length;
                double d0 = BoundaryMapping.dist(p, neck[k], b[0]);
                if (d0 < best) { best = d0; nearest = k; }
            }
            double radius = rMax + scale * dist;
            // orientation: the rest's triangles run like the border loop reversed; the neck runs the other way round
            double[] borderPoly = new double[2 * b.length];
            for (int k = 0; k < b.length; k++) { borderPoly[2 * k] = uv[2 * b[k]]; borderPoly[2 * k + 1] = uv[2 * b[k] + 1]; }
            double sense = BoundaryMapping.signedArea(borderPoly) < 0 ? 1 : -1;
            double[] t = BoundaryMapping.chordParameters(p, neck);
            double a0 = Math.atan2(uv[2 * b[0] + 1] - cv, uv[2 * b[0]] - cu);
            for (int k = 0; k < neck.length; k++) {
                double a = a0 + sense * 2 * Math.PI * (t[k] - t[nearest]);
                cList.add(neck[k]);
                cuv.add(cu + radius * Math.cos(a));
                cuv.add(cv + radius * Math.sin(a));
            }
        }
        int[] constrained = cList.stream().mapToInt(Integer::intValue).toArray();
        double[] cval = cuv.stream().mapToDouble(Double::doubleValue).toArray();
        // solved in the plane inverted in the circle of radius rMax about the face centre, where the
        // face border becomes the outer (convex for a circular border) loop and the neck the hole
        for (int k = 0; k < constrained.length; k++) invert(cval, k, cu, cv, rMax);
        Parameterizer par = new Parameterizer();
        par.precompute(p, outside, constrained);
        double[] ext = new double[2 * n];
        par.solve(cval, ext);
        for (int v : outside.vertices()) {
            if (!region.contains(v)) {
                invert(ext, v, cu, cv, rMax);
                out[2 * v] = ext[2 * v];
                out[2 * v + 1] = ext[2 * v + 1];
            }
        }
        return out;
    }
}
