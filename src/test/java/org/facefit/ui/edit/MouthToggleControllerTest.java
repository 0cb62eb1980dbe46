package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.mapping.MappingSession;
import org.junit.jupiter.api.Test;

/** The mouth toggle drives the session's real open/closed state (§4.4) as one undoable edit, recorded in the project. */
class MouthToggleControllerTest {
    /** Closing moves the lips' inner contours together on the generic head by at least this (dm). */
    static final double MIN_CLOSING_MOVE = 0.01;
    /** Undo recomputes the deformation from the rest shape: round-off only. */
    static final double TOL_UNDO_POS = 1e-9;
    /** Undo re-flattens exactly (endDrag); the iterative parts converge to 1e-10. */
    static final double TOL_UNDO_UV = 1e-8;

    @Test
    void toggleIsOneUndoableEditOnTheSessionState() {
        EditFixture f = new EditFixture();
        String mouth = MappingSession.MOUTH;
        MappingSession s = f.model.session();
        double[] pos0 = f.model.mesh().positions().clone(), uv0 = f.model.uvs();

        f.controller.setOpen(mouth, false);
        assertFalse(s.isTemplateOpen(mouth), "the session itself is closed");
        assertTrue(s.templateParameterNames(mouth).contains("w_middle"));
        assertFalse(s.project().template(mouth).orElseThrow().open(), "the project records it");
        assertEquals(1, f.undo.postedCount(), "one edit");
        double[] posClosed = f.model.mesh().positions().clone();
        assertTrue(EditFixture.maxDifference(pos0, posClosed) > MIN_CLOSING_MOVE);

        f.undo.manager().undo();
        assertTrue(s.isTemplateOpen(mouth));
        assertTrue(s.project().template(mouth).orElseThrow().open());
        assertTrue(EditFixture.maxDifference(pos0, f.model.mesh().positions()) < TOL_UNDO_POS, "undo restores the mesh");
        assertTrue(EditFixture.maxDifference(uv0, f.model.uvs()) < TOL_UNDO_UV, "undo restores the UVs");

        f.undo.manager().redo();
        assertFalse(s.isTemplateOpen(mouth));
        assertTrue(EditFixture.maxDifference(posClosed, f.model.mesh().positions()) < TOL_UNDO_POS, "redo closes again");
    }
}
