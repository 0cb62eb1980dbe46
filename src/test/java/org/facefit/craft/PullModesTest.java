package org.facefit.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Arrays;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.PcaSpace;
import org.junit.jupiter.api.Test;

/** §3.2: global mode lands in the global span; the region modes change only the working region. */
class PullModesTest {
    /** RMS distance of a global-mode face from its global projection, mesh units (decimetres): round-off. */
    static final double GLOBAL_RESIDUAL = 1e-9;
    /**
     * A pull must move the grabbed point by at least this share of the pull in the region modes (not be rectified away):
     * over the mouth's overlapping support a 3 mm lower-lip pull moves it 1.0 mm (working region) and 0.31 mm (regional).
     */
    static final double MIN_FOLLOW = 0.08;

    static final FaceSpace SPACE = FaceSpaces.defaultSpace();

    static CraftSession session() {
        return new CraftSession(PullDragTest.REF, SPACE, PullDragTest.norms(), CraftOptions.defaults());
    }

    static double[] pullNose(CraftSession s, PullMode mode, double[] d) {
        return pull(s, ContourCurve.NOSE, 9, mode, d);
    }

    static double[] pull(CraftSession s, ContourCurve c, int point, PullMode mode, double[] d) {
        s.beginCurvePull(c, point, mode);
        double[] out = null;
        for (int k = 1; k <= 4; k++) out = s.drag(d[0] * k / 4, d[1] * k / 4, d[2] * k / 4);
        s.endPull();
        return out;
    }

    @Test
    void globalModeLiesInTheGlobalSpan() {
        CraftSession s = session();
        double[] before = s.positions();
        double[] out = pullNose(s, PullMode.GLOBAL, new double[] {0, -0.02, 0.04});
        PcaSpace g = SPACE.global();
        double[] residual = g.reconstructionError(out);
        assertTrue(residual[0] < GLOBAL_RESIDUAL, "RMS residual " + residual[0]);
        double standardResidual = g.reconstructionError(before)[0];
        System.out.printf("global mode: residual %.3g (standard face %.3g)%n", residual[0], standardResidual);
        int tip = PullDragTest.REF.curve(ContourCurve.NOSE)[9];
        assertTrue(out[3 * tip + 2] - before[3 * tip + 2] > 0, "the nose did not come forward");
    }

    @Test
    void regionModesChangeOnlyTheWorkingRegion() {
        // a region mode changes the working region's support (the region and its fade band), nothing else
        for (PullMode mode : new PullMode[] {PullMode.WORKING_REGION, PullMode.REGIONAL}) {
            CraftSession s = session();
            double[] before = s.positions();
            double[] d = {0, -0.03, 0.01};
            double[] out = pull(s, ContourCurve.LOWER_LIP, 16, mode, d);
            int[] region = PullDragTest.REF.regionSupport(FaceRegion.MOUTH);
            int changedInside = 0;
            for (int v = 0; v < before.length / 3; v++) {
                boolean changed = out[3 * v] != before[3 * v] || out[3 * v + 1] != before[3 * v + 1] || out[3 * v + 2] != before[3 * v + 2];
                boolean inside = Arrays.binarySearch(region, v) >= 0;
                if (!inside) assertTrue(!changed, mode + ": vertex " + v + " outside the mouth support changed");
                else if (changed) changedInside++;
            }
            assertTrue(changedInside > 10, mode + ": only " + changedInside + " region vertices changed");
            int g = PullDragTest.REF.curve(ContourCurve.LOWER_LIP)[16];
            double moved = before[3 * g + 1] - out[3 * g + 1];
            System.out.printf("%s: lower lip point moved %.2f mm down for a 3 mm pull; %d region vertices changed%n", mode.id(),
                    moved * 100,
                    changedInside);
            assertTrue(moved > MIN_FOLLOW * -d[1], mode + ": moved " + moved);
        }
    }

    @Test
    void undoRestoresTheFaceExactlyAndRedoReappliesIt() {
        CraftSession s = session();
        double[] standard = s.positions();
        double[] first = pullNose(s, PullMode.GLOBAL, new double[] {0, 0, 0.03});
        s.beginVertexPull(1120, PullMode.REGIONAL);
        s.drag(0, -0.03, 0);
        double[] second = s.positions();
        s.endPull();
        assertEquals(2, s.gestures().size());
        s.undo();
        assertTrue(Arrays.equals(first, s.positions()), "undo of the second pull");
        s.undo();
        assertTrue(Arrays.equals(standard, s.positions()), "undo of the first pull");
        assertTrue(Arrays.equals(standard, s.mesh().positions()), "the mesh follows");
        s.redo();
        s.redo();
        assertTrue(Arrays.equals(second, s.positions()), "redo");
        s.reset();
        assertTrue(Arrays.equals(standard, s.positions()), "reset");
        assertEquals(0, s.gestures().size());
        s.undo();
        assertTrue(Arrays.equals(second, s.positions()), "undo of the reset");
        s.beginVertexPull(1120, PullMode.NONE);
        s.drag(0, 0.02, 0);
        s.cancelPull();
        assertTrue(Arrays.equals(second, s.positions()), "cancel");
    }

    @Test
    void aSavedStateReadsBackBitForBit() throws Exception {
        CraftSession s = session();
        pullNose(s, PullMode.WORKING_REGION, new double[] {0.01, 0, 0.02});
        com.fasterxml.jackson.databind.ObjectMapper om = new com.fasterxml.jackson.databind.ObjectMapper();
        String json = CraftStateIO.toJson(s.state(), om).toString();
        CraftState back = CraftStateIO.fromJson(om.readTree(json), "test", s.face().mesh().vertexCount());
        assertTrue(Arrays.equals(s.positions(), back.positions()));
        assertEquals(s.gestures().get(0).handle(), back.gestures().get(0).handle());
        CraftSession t = session();
        t.restore(back);
        assertTrue(Arrays.equals(s.positions(), t.positions()));
    }

    @Test
    void stagesOfOnePullHoldEveryMode() {
        CraftFace face = CraftFace.of(PullDragTest.REF);
        int[] chain = face.curve(ContourCurve.LOWER_LIP);
        PullStages st = PullStages.of(face, face.mesh().positions(), PullHandle.curvePoint(ContourCurve.LOWER_LIP, 16, chain[16]),
                new double[] {0, -0.03, 0.01}, 4, CraftOptions.defaults(), PullDragTest.norms(),
                new CraftRectifier(SPACE, PullDragTest.REF));
        assertEquals(PullMode.values().length, st.byMode().size());
        assertEquals(FaceRegion.MOUTH, st.region());
        assertTrue(st.roi().length > st.constrained().length && st.constrained().length > 3);
        assertEquals(1, Arrays.stream(st.peel()).max().orElse(0), 1e-12);
        assertTrue(!Arrays.equals(st.byMode().get(PullMode.NONE), st.byMode().get(PullMode.GLOBAL)));
    }
}
