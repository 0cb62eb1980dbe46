package org.facefit.craft;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.facespace.ContourCurve;
import org.facefit.teach.StageTable;
import org.facefit.teach.craft.PullStage;
import org.facefit.teach.craft.PullTables;
import org.junit.jupiter.api.Test;

/**
 * The session's last pull for the teaching stepper: there only while the last step of the history is
 * a pull, replayed from the face the pull started from (a one-step replay gives the pulled face
 * again), the session's face untouched; every stage has a table with rows.
 */
class LastPullStagesTest {
    /** A one-step replay solves the same system as the one-step drag: equal up to round-off (mesh units). */
    static final double REPLAY_TOLERANCE = 1e-12;

    @Test
    void theLastPullIsReplayedFromItsStartAndOnlyWhileItIsTheLastStep() {
        CraftSession s = PullModesTest.session();
        assertTrue(s.lastPullStages(1).isEmpty(), "nothing pulled yet");
        double[] d = {0, 0.02, 0.01};
        s.beginCurvePull(ContourCurve.NOSE, 9, PullMode.WORKING_REGION);
        s.drag(d[0], d[1], d[2]);
        assertTrue(s.lastPullStages(1).isEmpty(), "a pull is open");
        s.endPull();
        double[] pulled = s.positions();
        PullStages st = s.lastPullStages(1).orElseThrow();
        assertArrayEquals(pulled, s.positions(), "the replay leaves the session's face as it is");
        assertArrayEquals(s.standardFace(), st.before(), "the pull started from the standard face");
        assertEquals(s.face().curve(ContourCurve.NOSE)[9], st.handle().vertex());
        assertEquals(PullMode.values().length, st.byMode().size(), "every mode");
        assertArrayEquals(pulled, st.byMode().get(PullMode.WORKING_REGION), REPLAY_TOLERANCE, "the replay gives the pulled face");
        for (PullStage stage : PullStage.values()) {
            StageTable t = PullTables.of(stage, st);
            assertFalse(t.rows().isEmpty(), stage + " has numbers");
            for (var r : t.rows()) assertEquals(t.header().size(), r.size(), stage + " row width");
        }
        s.undo();
        assertTrue(s.lastPullStages(1).isEmpty(), "after an undo the last step is not a pull");
        s.redo();
        assertTrue(s.lastPullStages(1).isPresent(), "the redone pull is the last step again");
        s.reset();
        assertTrue(s.lastPullStages(1).isEmpty(), "after a reset");
    }
}
