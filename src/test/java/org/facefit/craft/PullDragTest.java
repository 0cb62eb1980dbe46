package org.facefit.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.ReferenceModel;
import org.junit.jupiter.api.Test;

/** Eq. 2 without FAE and PCA: the SOI takes its targets, far vertices stay, zero pull changes nothing. */
class PullDragTest {
    /** Largest distance of a C1 vertex from its target, as a share of the pull, with hard constraints. */
    static final double HARD_TARGET_TOLERANCE = 1e-3;
    /** The same with the default soft weight. */
    static final double SOFT_TARGET_TOLERANCE = 0.05;
    static final ReferenceModel REF = ReferenceModel.embedded();

    static ConstraintSet norms() {
        return AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
    }

    @Test
    void curvePullReachesItsTargetsAndLeavesFarVerticesAlone() {
        for (double weight : new double[] {CraftOptions.HARD, CraftOptions.SOFT}) {
            CraftFace face = CraftFace.of(REF);
            double[] before = face.mesh().positions().clone();
            CraftOptions o = CraftOptions.defaults().withoutFae().withConstraintWeight(weight);
            int[] chain = face.curve(ContourCurve.NOSE);
            PullDrag d = new PullDrag(face, before, PullHandle.curvePoint(ContourCurve.NOSE, 9, chain[9]), PullMode.NONE, o, null, null);
            double[] pull = {0, -0.03, 0.05};
            double[] out = null;
            for (int s = 1; s <= 4; s++) out = d.step(new double[] {pull[0] * s / 4, pull[1] * s / 4, pull[2] * s / 4});
            double len = Math.sqrt(pull[1] * pull[1] + pull[2] * pull[2]);
            double[] t = d.constraintTargets();
            int[] c = d.constrained();
            double worst = 0;
            for (int i = 0; i < c.length; i++) {
                double dx = out[3 * c[i]] - t[3 * i], dy = out[3 * c[i] + 1] - t[3 * i + 1], dz = out[3 * c[i] + 2] - t[3 * i + 2];
                worst = Math.max(worst, Math.sqrt(dx * dx + dy * dy + dz * dz));
            }
            double tol = weight == CraftOptions.HARD ? HARD_TARGET_TOLERANCE : SOFT_TARGET_TOLERANCE;
            assertTrue(worst <= tol * len, "weight " + weight + ": C1 error " + worst + " > " + tol * len);
            // the grabbed vertex moved by the pull
            int g = chain[9];
            assertEquals(before[3 * g + 2] + pull[2], out[3 * g + 2], tol * len);
            int moved = 0;
            for (int v = 0; v < before.length / 3; v++) {
                boolean changed = out[3 * v] != before[3 * v] || out[3 * v + 1] != before[3 * v + 1] || out[3 * v + 2] != before[3 * v + 2];
                if (changed) moved++;
                if (!d.roi().contains(v) || java.util.Arrays.binarySearch(d.roi().fixed(), v) >= 0) {
                    assertTrue(!changed, "vertex " + v + " outside the ROI moved");
                }
            }
            assertTrue(moved > c.length, "only " + moved + " vertices moved");
        }
    }

    @Test
    void zeroPullGivesTheFaceBack() {
        CraftFace face = CraftFace.of(REF);
        double[] before = face.mesh().positions().clone();
        PullDrag d = new PullDrag(face, before, PullHandle.anywhere(297), PullMode.NONE, CraftOptions.defaults(), norms(), null);
        double[] out = d.step(new double[3]);
        double worst = 0;
        for (int i = 0; i < out.length; i++) worst = Math.max(worst, Math.abs(out[i] - before[i]));
        assertTrue(worst < 1e-9, "zero pull moved a vertex by " + worst);
    }

    @Test
    void segmentGrowsWithThePull() {
        CraftFace face = CraftFace.of(REF);
        int[] chain = face.curve(ContourCurve.UPPER_LIP);
        SegmentOfInterest s = new SegmentOfInterest(chain, false, chain.length / 2, face.mesh().positions(), 0.1, 2.5, 0.35);
        int small = s.segment(0.01).length, big = s.segment(0.08).length;
        assertTrue(big > small, "segment " + small + " → " + big + " points");
        assertEquals(1, s.weight(chain.length / 2, 0.05), 1e-12);
    }

    @Test
    void aRefinedPullIsTheCoarsePullSubdivided() {
        Refinement r = Refinement.of(CraftFace.of(REF), 1);
        CraftFace fine = r.fine();
        double[] before = fine.mesh().positions().clone();
        int[] chain = r.coarse().curve(ContourCurve.NOSE);
        PullHandle h = PullHandle.curvePoint(ContourCurve.NOSE, 9, chain[9]);
        RefinedDrag d = new RefinedDrag(r, before, h, PullMode.NONE, CraftOptions.defaults(), norms(), null);
        double[] out = d.step(new double[] {0, -0.02, 0.04});
        double[] coarse = d.coarseDrag().result();
        int n0 = coarse.length / 3;
        for (int i = 0; i < coarse.length; i++) assertEquals(coarse[i], out[i], 0, "coarse vertex coordinate " + i);
        org.facefit.mesh.MeshTopology t = r.coarse().topology();
        for (int e = 0; e < t.edgeCount(); e++) {
            for (int c = 0; c < 3; c++) {
                double mid = 0.5 * (coarse[3 * t.edgeA(e) + c] + coarse[3 * t.edgeB(e) + c]);
                assertEquals(mid, out[3 * (n0 + e) + c], 1e-12, "edge vertex " + (n0 + e));
            }
        }
        assertEquals(chain[9], r.coarseVertex(chain[9]));
        assertEquals(t.edgeA(5), r.coarseVertex(n0 + 5));
    }
}
