package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;
import org.junit.jupiter.api.Test;

class BarycentricMapperTest {
    /** Texture size of the embedded photo. */
    static final int TEXTURE = 512;
    /** §4.3 requirement: a feature point lands on its texture point to well under half a pixel. */
    static final double TOL_FEATURE_PX = 0.5;
    /** Exact interpolation / linear precision, up to round-off. */
    static final double TOL_EXACT = 1e-9;

    /** Face region flattened with its border on a circle and the eye/mouth holes free. */
    private record Setup(Mesh head, MeshRegion face, List<int[]> loops, double[] flat) {}

    private static Setup setup() {
        Mesh head = TestMeshes.head();
        MeshRegion face = TestMeshes.headFace(head);
        int[] outer = face.outerLoop(head.positions());
        Parameterizer par = new Parameterizer();
        par.precompute(head.positions(), face, outer);
        double[] flat = new double[2 * head.vertexCount()];
        par.solve(BoundaryMapping.toCircle(head.positions(), outer, 0.5, 0.5, 0.5), flat);
        List<int[]> loops = new ArrayList<>();
        loops.add(outer);
        for (int[] l : face.boundaryLoops()) if (l != outer) loops.add(l);
        return new Setup(head, face, loops, flat);
    }

    /** Every 4th loop vertex is a feature point. */
    private static List<int[]> everyFourth(List<int[]> loops) {
        List<int[]> c = new ArrayList<>();
        for (int[] l : loops) {
            int[] idx = new int[(l.length + 3) / 4];
            for (int k = 0; k < idx.length; k++) idx[k] = 4 * k;
            c.add(idx);
        }
        return c;
    }

    /**
     * Texture points as a photo would give them: the frontal projection (x, y) of the control
     * vertices, scaled into the unit square. Consistent placement of border and holes.
     */
    private static double[] texturePoints(Setup s, List<int[]> controls) {
        double[] p = s.head().positions();
        int n = 0;
        for (int[] c : controls) n += c.length;
        double[] t = new double[2 * n];
        int k = 0;
        for (int l = 0; l < controls.size(); l++) {
            for (int i : controls.get(l)) {
                int v = s.loops().get(l)[i];
                t[2 * k] = 0.5 + 0.4 * p[3 * v];
                t[2 * k + 1] = 0.5 + 0.4 * (p[3 * v + 1] - 7.2);
                k++;
            }
        }
        return t;
    }

    @Test
    void featureAndContourPointsLandOnTheirTexturePoints() {
        Setup s = setup();
        List<int[]> ctl = everyFourth(s.loops());
        ContourInterpolation interp = ContourInterpolation.chordLength(s.head().positions(), s.loops(), ctl);
        BarycentricMapper m = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        double[] tex = texturePoints(s, ctl);
        double[] uv = new double[2 * s.head().vertexCount()];
        m.map(tex, uv);
        double[] poly = interp.apply(tex);
        int p = 0;
        for (int[] l : s.loops()) for (int v : l) {
            assertEquals(poly[2 * p], uv[2 * v], TOL_EXACT);
            assertEquals(poly[2 * p + 1], uv[2 * v + 1], TOL_EXACT);
            p++;
        }
        // feature points in pixels, through the quality meter
        List<Integer> fv = new ArrayList<>();
        for (int l = 0; l < s.loops().size(); l++) for (int i : ctl.get(l)) fv.add(s.loops().get(l)[i]);
        int[] features = fv.stream().mapToInt(Integer::intValue).toArray();
        MappingQuality q = MappingQualityMeter.measure(s.head().positions(), s.face().triangles(), uv, features, tex, TEXTURE, TEXTURE);
        assertTrue(q.featureErrorMaxPx() < TOL_FEATURE_PX, q.summary());
    }

    @Test
    void movingOneTexturePointEqualsAFullRemap() {
        Setup s = setup();
        List<int[]> ctl = everyFourth(s.loops());
        ContourInterpolation interp = ContourInterpolation.chordLength(s.head().positions(), s.loops(), ctl);
        BarycentricMapper m = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        double[] tex = texturePoints(s, ctl);
        double[] uv = new double[2 * s.head().vertexCount()];
        m.map(tex, uv);
        int k = 5;
        m.moveControl(k, tex[2 * k] + 0.03, tex[2 * k + 1] - 0.02, uv);
        tex[2 * k] += 0.03;
        tex[2 * k + 1] -= 0.02;
        BarycentricMapper again = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        double[] full = new double[uv.length];
        again.map(tex, full);
        for (int v : s.face().vertices()) {
            assertEquals(full[2 * v], uv[2 * v], TOL_EXACT);
            assertEquals(full[2 * v + 1], uv[2 * v + 1], TOL_EXACT);
        }
    }

    /** Round-off between the vectorised row kernel and the textbook evaluation (angles by atan2). */
    static final double TOL_ROW_REFERENCE = 1e-10;

    /**
     * Every row of M equals the mean value coordinates of Hormann–Floater 2006 (Eq. 7) evaluated
     * the textbook way — signed angles by atan2, tan(α/2), each loop oriented with the domain on its
     * left — then pushed through the contour interpolation; before and after updateRows on a
     * perturbed flattening (the kernel's extended polygon layout and control-pair runs).
     */
    @Test
    void rowsEqualTheTextbookMeanValueCoordinates() {
        Setup s = setup();
        List<int[]> ctl = everyFourth(s.loops());
        ContourInterpolation interp = ContourInterpolation.chordLength(s.head().positions(), s.loops(), ctl);
        BarycentricMapper m = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        assertRowsMatchReference(m, s.flat(), s.loops(), interp, s.face().vertices());
        // perturb the flattening smoothly (polygons included) and update every third row
        double[] flat = s.flat().clone();
        for (int v = 0; v < flat.length / 2; v++) {
            double x = flat[2 * v], y = flat[2 * v + 1];
            flat[2 * v] = x + 0.01 * Math.sin(3 * y);
            flat[2 * v + 1] = y + 0.01 * Math.cos(2 * x);
        }
        int[] fv = s.face().vertices();
        int[] rows = new int[(fv.length + 2) / 3];
        for (int i = 0; i < rows.length; i++) rows[i] = fv[3 * i];
        m.updateRows(rows, flat);
        assertRowsMatchReference(m, flat, s.loops(), interp, rows);
    }

    /** The drag step's one-pass update + remap writes the same UVs as updateRows then mapRows. */
    @Test
    void updateRowsWithUvEqualsUpdateThenMapRows() {
        Setup s = setup();
        List<int[]> ctl = everyFourth(s.loops());
        ContourInterpolation interp = ContourInterpolation.chordLength(s.head().positions(), s.loops(), ctl);
        BarycentricMapper a = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        BarycentricMapper b = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), interp);
        double[] tex = texturePoints(s, ctl);
        double[] ua = new double[2 * s.head().vertexCount()], ub = ua.clone();
        a.map(tex, ua);
        b.map(tex, ub);
        double[] flat = s.flat().clone();
        for (int v = 0; v < flat.length / 2; v++) flat[2 * v] += 0.02 * Math.sin(5 * flat[2 * v + 1]);
        int[] rows = s.face().vertices();
        a.updateRows(rows, flat, interp, ua);
        b.updateRows(rows, flat, interp);
        b.mapRows(rows, ub);
        double moved = 0;
        for (int i = 0; i < ua.length; i++) {
            assertEquals(ub[i], ua[i], TOL_EXACT, "uv " + i);
            moved = Math.max(moved, Math.abs(ua[i]));
        }
        assertTrue(moved > 0);
    }

    private static void assertRowsMatchReference(BarycentricMapper m, double[] flat, List<int[]> loops, ContourInterpolation interp, int[] rows) {
        // orient: outer (largest |area|) counter-clockwise, holes clockwise; keep each slot's interpolation row
        int outer = 0;
        double best = -1;
        for (int l = 0; l < loops.size(); l++) {
            double a = Math.abs(BoundaryMapping.signedArea(positions(flat, loops.get(l))));
            if (a > best) { best = a; outer = l; }
        }
        boolean[] onPoly = new boolean[flat.length / 2];
        for (int[] l : loops) for (int v : l) onPoly[v] = true;
        int c = interp.controlCount();
        int checked = 0;
        for (int v : rows) {
            if (onPoly[v]) continue;
            double x = flat[2 * v], y = flat[2 * v + 1];
            double[] row = new double[c];
            double sum = 0;
            int base = 0;
            for (int l = 0; l < loops.size(); l++) {
                int[] loop = loops.get(l);
                int n = loop.length;
                boolean flip = (l == outer) != (BoundaryMapping.signedArea(positions(flat, loop)) > 0);
                double[] wl = new double[n];
                for (int i = 0; i < n; i++) {
                    int pi = flip ? n - 1 - i : i;
                    int prev = flip ? (pi + 1) % n : (pi + n - 1) % n, next = flip ? (pi + n - 1) % n : (pi + 1) % n;
                    double ax = flat[2 * loop[pi]] - x, ay = flat[2 * loop[pi] + 1] - y;
                    double px = flat[2 * loop[prev]] - x, py = flat[2 * loop[prev] + 1] - y;
                    double nx = flat[2 * loop[next]] - x, ny = flat[2 * loop[next] + 1] - y;
                    double aPrev = Math.atan2(px * ay - py * ax, px * ax + py * ay);
                    double aNext = Math.atan2(ax * ny - ay * nx, ax * nx + ay * ny);
                    wl[pi] = (Math.tan(aPrev / 2) + Math.tan(aNext / 2)) / Math.hypot(ax, ay);
                    sum += wl[pi];
                }
                for (int i = 0; i < n; i++) for (int k = 0; k < c; k++) row[k] += wl[i] * interp.coefficient(base + i, k);
                base += n;
            }
            for (int k = 0; k < c; k++) assertEquals(row[k] / sum, m.coefficient(v, k), TOL_ROW_REFERENCE, "vertex " + v + ", control " + k);
            checked++;
        }
        assertTrue(checked > 100, "only " + checked + " interior rows checked");
    }

    private static double[] positions(double[] flat, int[] loop) {
        double[] p = new double[2 * loop.length];
        for (int i = 0; i < loop.length; i++) { p[2 * i] = flat[2 * loop[i]]; p[2 * i + 1] = flat[2 * loop[i] + 1]; }
        return p;
    }

    @Test
    void linearPrecisionWithHoles() {
        // texture polygon = an affine image of the flattened polygons → every UV is that affine image
        Setup s = setup();
        int total = 0;
        for (int[] l : s.loops()) total += l.length;
        double[] a = {0.8, 0.1, 0.05, -0.2, 0.9, 0.1};
        double[] tex = new double[2 * total];
        int p = 0;
        for (int[] l : s.loops()) for (int v : l) {
            double x = s.flat()[2 * v], y = s.flat()[2 * v + 1];
            tex[2 * p] = a[0] * x + a[1] * y + a[2];
            tex[2 * p + 1] = a[3] * x + a[4] * y + a[5];
            p++;
        }
        BarycentricMapper m = BarycentricMapper.precompute(s.flat(), s.face(), s.loops(), ContourInterpolation.identity(total));
        double[] uv = new double[2 * s.head().vertexCount()];
        m.map(tex, uv);
        for (int v : s.face().vertices()) {
            double x = s.flat()[2 * v], y = s.flat()[2 * v + 1];
            assertEquals(a[0] * x + a[1] * y + a[2], uv[2 * v], TOL_EXACT);
            assertEquals(a[3] * x + a[4] * y + a[5], uv[2 * v + 1], TOL_EXACT);
        }
    }

    @Test
    void directVariantPutsTheContourOnTheTexture() {
        Setup s = setup();
        List<int[]> ctl = everyFourth(s.loops());
        ContourInterpolation interp = ContourInterpolation.chordLength(s.head().positions(), s.loops(), ctl);
        DirectMapper d = DirectMapper.precompute(s.head().positions(), s.face(), s.loops(), interp, Parameterizer.OrderingKind.MINIMUM_DEGREE);
        double[] tex = texturePoints(s, ctl);
        double[] uv = new double[2 * s.head().vertexCount()];
        d.map(tex, uv);
        double[] poly = interp.apply(tex);
        int p = 0;
        for (int[] l : s.loops()) for (int v : l) {
            assertEquals(poly[2 * p], uv[2 * v], TOL_EXACT);
            assertEquals(poly[2 * p + 1], uv[2 * v + 1], TOL_EXACT);
            p++;
        }
        // (no embedding claim: the frontal projection of the lips and eyelids folds, and so may this)
    }
}
