package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** The drag window built ahead of a drag ({@link MappingSession#prepareDrag}) and kept across drags. */
class DragWindowReuseTest {
    /** Same computation on the same state, only at another moment: equal up to round-off. */
    static final double TOL_SAME_UV = 1e-12;
    /** As MappingSessionTest: a windowed drag step within half a texture pixel of the exact map. */
    static final double TOL_DRAG_APPROX_PX = 0.5;
    /** As MappingSessionTest: after endDrag equal to a fresh session on the deformed mesh. */
    static final double TOL_EXACT_UV = 1e-8;

    /** The linear stage (untangle off): the drag step's approximation is of the linear map. */
    private static MappingSession fitted() {
        MappingSession s = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512).untangle(false);
        s.solve();
        s.fitTemplates();
        return s;
    }

    @Test
    void preparedWindowGivesTheSameFirstStep() {
        MappingSession a = fitted(), b = fitted();
        a.prepareDrag(MappingSession.MOUTH);
        assertEquals(1, a.dragWindowBuilds());
        double[] q = a.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.04;
        a.setTemplateParameters(MappingSession.MOUTH, q);
        b.setTemplateParameters(MappingSession.MOUTH, q);
        assertEquals(1, a.dragWindowBuilds(), "the drag used the prepared window");
        assertEquals(1, b.dragWindowBuilds());
        double[] ua = a.uvs(), ub = b.uvs();
        for (int i = 0; i < ua.length; i++) assertEquals(ub[i], ua[i], TOL_SAME_UV, "uv " + i);
    }

    @Test
    void secondDragReusesTheWindowAndEndsExact() {
        MappingSession s = fitted();
        double[] q = s.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.04;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        s.endDrag();
        // second drag: further out, with the first drag's window (factored at the undeformed mouth)
        q[0] *= 1.04;
        q[1] -= 0.01;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        q[0] *= 1.01;
        s.setTemplateParameters(MappingSession.MOUTH, q);
        assertEquals(1, s.dragWindowBuilds(), "the second drag reused the window");
        assertTrue(s.lastDragWindowUnknowns() > 0);
        double[] approx = s.uvs();
        s.endDrag();
        double[] exact = s.uvs();
        double[] fresh = new MappingSession(Project.defaultProject(), s.mesh().copy(), 512, 512).untangle(false).solve();
        double worst = 0;
        for (int i = 0; i < exact.length; i++) {
            worst = Math.max(worst, Math.abs(approx[i] - exact[i]) * 512);
            assertEquals(fresh[i], exact[i], TOL_EXACT_UV, "uv " + i + " after endDrag vs a fresh session on the deformed mesh");
        }
        System.out.println("second drag with the reused window: max " + worst + " px from the exact map");
        assertTrue(worst < TOL_DRAG_APPROX_PX, "drag-step UVs off by " + worst + " px");
    }

    @Test
    void anotherTemplateBuildsItsOwnWindow() {
        MappingSession s = fitted();
        s.prepareDrag(MappingSession.MOUTH);
        double[] e = s.templateParameters(MappingSession.LEFT_EYE);
        e[0] *= 1.03;
        s.setTemplateParameters(MappingSession.LEFT_EYE, e);
        s.endDrag();
        assertEquals(2, s.dragWindowBuilds());
        double[] exact = s.uvs();
        double[] fresh = new MappingSession(Project.defaultProject(), s.mesh().copy(), 512, 512).untangle(false).solve();
        for (int i = 0; i < exact.length; i++) assertEquals(fresh[i], exact[i], TOL_EXACT_UV, "uv " + i);
    }
}
