package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.correspond.Correspondence;
import org.facefit.data.EmbeddedData;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The session's lifecycle follows the transitions written in {@link SessionState}. */
class SessionStateTest {
    /** The linear stage only (untangle off): the states do not depend on it, and it is faster. */
    private static MappingSession session() {
        return new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512).untangle(false);
    }

    @Test
    void precomputeSolveDragAndEndDrag() {
        MappingSession s = session();
        assertEquals(SessionState.EMPTY, s.state());
        s.precompute();
        assertEquals(SessionState.PRECOMPUTED, s.state());
        s.solve();
        assertEquals(SessionState.MAPPED, s.state());
        s.fitTemplates();
        assertEquals(SessionState.MAPPED, s.state(), "fitting moves nothing");
        double[] q = s.templateParameters(MappingSession.MOUTH);
        s.setTemplateParameters(MappingSession.MOUTH, q);
        assertEquals(SessionState.MAPPED, s.state(), "equal parameters are no drag step");
        q[0] *= 1.03;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        assertEquals(SessionState.DRAG_WINDOW, s.state(), "the mouth's region stays inside the face");
        assertTrue(s.isDragging());
        s.solve();
        assertEquals(SessionState.DRAG_WINDOW, s.state(), "a solve keeps the drag");
        s.endDrag();
        assertEquals(SessionState.MAPPED, s.state());
        assertFalse(s.isDragging());
    }

    @Test
    void optionsInvalidateAndEditsMapAgain() {
        MappingSession s = session();
        s.solve();
        s.variant(MappingSession.Variant.DIRECT);
        assertEquals(SessionState.EMPTY, s.state());
        assertFalse(s.isPrecomputed());
        s.uvs();
        assertEquals(SessionState.MAPPED, s.state());
        s.fitTemplates();
        double[] q = s.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.03;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        assertEquals(SessionState.DRAG_GLOBAL, s.state(), "the direct variant re-flattens globally");
        s.endDrag();
        Correspondence c = s.project().correspondences().all().iterator().next();
        s.moveMeshPoint(c.id(), c.mesh());
        assertEquals(SessionState.MAPPED, s.state(), "an edit precomputes and solves again");
    }

    @Test
    void aTexturePointMoveMapsAPrecomputedSession() {
        MappingSession s = session();
        s.precompute();
        Correspondence c = s.project().correspondences().byId(s.controlIds()[0]);
        s.moveTexturePoint(c.id(), c.texture().x() + 1, c.texture().y());
        assertEquals(SessionState.MAPPED, s.state());
    }
}
