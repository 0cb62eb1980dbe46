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
