package org.facefit.craft;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.facespace.ContourCurve;
import org.junit.jupiter.api.Test;

/** Eq. 1: with FAE on, a pull that breaks a proportion leaves it closer to its norm than without. */
class FaeTest {
    /** The FAE pull must remove at least this share of the proportion's z-score change. */
    static final double MIN_IMPROVEMENT = 0.2;
    static final ContourCurve CURVE = ContourCurve.NOSE;

    @Test
    void faeKeepsAWidenedNoseCloserToItsProportionNorms() {
        ConstraintSet norms = PullDragTest.norms();
        CraftFace probe = CraftFace.of(PullDragTest.REF);
        int ex = probe.landmarks().get("al_l");
        int[] chain = probe.curve(CURVE);
        int point = indexOf(chain, ex);
        assertTrue(point >= 0, "al_l is on the nose's curve");
        // 6 mm outwards: the nose gets much wider. Measured (z standard / without FAE / with FAE):
        // nasal_index 0.10 / 1.96 / 1.10, nose_face_width_index 0.72 / 3.01 / 1.95, nasal_mouth_width_index -0.17 / 1.51 / 0.71
        double[] pull = {0.06, 0, 0};
        double[] off = pulled(probe, point, pull, norms, 0);
        double[] on = pulled(probe, point, pull, norms, CraftOptions.defaults().faeShare());
        PullDrag d = new PullDrag(CraftFace.of(PullDragTest.REF), probe.mesh().positions().clone(),
                PullHandle.curvePoint(CURVE, point, ex), PullMode.NONE, CraftOptions.defaults(), norms, null);
        assertFalse(d.fae().isEmpty(), "ex_r has FAE terms");
        FaceMeasurer m = new FaceMeasurer(norms, 100);
        Map<String, Integer> lm = probe.landmarks();
        AnthropometryReport r0 = m.measure(probe.mesh().positions(), lm), rOff = m.measure(off, lm), rOn = m.measure(on, lm);
        StringBuilder why = new StringBuilder();
        int checked = 0;
        for (AnthropometricTargets.Term t : d.fae().terms()) {
            double z0 = z(r0, t.proportion()), zOff = z(rOff, t.proportion()), zOn = z(rOn, t.proportion());
            why.append(String.format(java.util.Locale.ROOT, "%s: standard %.2f, pulled without FAE %.2f, with FAE %.2f%n",
                    t.proportion(), z0,
                    zOff, zOn));
            if (Math.abs(zOff) > Math.abs(z0) + 0.5) {
                checked++;
                assertTrue(Math.abs(zOn) < Math.abs(zOff) - MIN_IMPROVEMENT * (Math.abs(zOff) - Math.abs(z0)), why.toString());
            }
        }
        System.out.print(why);
        assertTrue(checked > 0, "no proportion was broken by the pull:\n" + why);
    }

    static double[] pulled(CraftFace probe, int point, double[] pull, ConstraintSet norms, double fae) {
        CraftFace face = CraftFace.of(PullDragTest.REF);
        int v = face.curve(CURVE)[point];
        PullDrag d = new PullDrag(face, face.mesh().positions().clone(), PullHandle.curvePoint(CURVE, point, v), PullMode.NONE,
                CraftOptions.defaults().withFae(fae), norms, null);
        double[] out = null;
        for (int s = 1; s <= 4; s++) out = d.step(new double[] {pull[0] * s / 4, pull[1] * s / 4, pull[2] * s / 4});
        return out;
    }

    static double z(AnthropometryReport r, String proportion) {
        return r.proportions().stream().filter(p -> p.proportion().id().equals(proportion)).findFirst().orElseThrow().z();
    }

    static int indexOf(int[] a, int v) {
        for (int i = 0; i < a.length; i++) if (a[i] == v) return i;
        return -1;
    }
}
