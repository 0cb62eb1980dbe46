package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.template.MouthTemplate;
import org.junit.jupiter.api.Test;

/** The real open/closed mouth state of a session (FaceFit paper §4.4: closing merges middle curves 1 and 2). */
class MouthOpenCloseTest {
    /** Closing moves the lips' inner contours together: at least this far (dm) somewhere on the generic head (its mouth is about 0.1 dm open). */
    static final double MIN_CLOSING_MOVE = 0.01;
    /** Closing changes the UVs of the mouth region by at least this much (UV units, 1/512 of the texture ≈ one pixel). */
    static final double MIN_UV_CHANGE = 1.0 / 512;
    /** Closing and back: positions are recomputed from the rest shape (direct solve; round-off only). */
    static final double TOL_BACK_POS = 1e-9;
    /** UVs after returning: the exact re-flatten of endDrag, the same system as at the start (iterative parts to 1e-10). */
    static final double TOL_BACK_UV = 1e-8;
    /** Merged parameters are the mean of the two middle curves: arithmetic only. */
    static final double TOL_MEAN = 1e-15;

    private static MappingSession fitted() {
        MappingSession s = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512);
        s.solve();
        s.fitTemplates();
        return s;
    }

    private static double maxDiff(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }

    @Test
    void closingMergesTheMiddleCurvesDeformsAndRemaps() {
        MappingSession s = fitted();
        String mouth = MappingSession.MOUTH;
        Mesh m = s.mesh();
        double[] pos0 = m.positions().clone(), uv0 = s.uvs();
        TemplateState before = s.templateState();
        List<String> openNames = s.templateParameterNames(mouth);
        double[] open = s.templateParameters(mouth);
        assertTrue(s.isTemplateOpen(mouth));
        assertTrue(openNames.contains("w_middle1") && openNames.contains("w_middle2"));

        s.setTemplateOpen(mouth, false);

        assertFalse(s.isTemplateOpen(mouth));
        assertFalse(s.isDragging(), "closing ends its drag step");
        List<String> closedNames = s.templateParameterNames(mouth);
        assertEquals(List.of("L", "w_upper1", "h_upper1", "w_upper2", "h_upper2", "w_middle", "h_middle", "w_lower", "h_lower"), closedNames);
        double[] closed = s.templateParameters(mouth);
        assertEquals(0.5 * (open[openNames.indexOf("w_middle1")] + open[openNames.indexOf("w_middle2")]), closed[closedNames.indexOf("w_middle")], TOL_MEAN);
        assertEquals(0.5 * (open[openNames.indexOf("h_middle1")] + open[openNames.indexOf("h_middle2")]), closed[closedNames.indexOf("h_middle")], TOL_MEAN);
        assertEquals(List.of(MouthTemplate.UPPER1, MouthTemplate.UPPER2, MouthTemplate.MIDDLE, MouthTemplate.LOWER), s.template(mouth).curveNames());
        assertTrue(maxDiff(pos0, m.positions()) > MIN_CLOSING_MOVE, "the mesh closes: moved " + maxDiff(pos0, m.positions()));
        assertTrue(maxDiff(uv0, s.uvs()) > MIN_UV_CHANGE, "the UVs are remapped: changed " + maxDiff(uv0, s.uvs()));
        // the fitted parameters are given in the closed form too
        assertEquals(closedNames.size(), s.fittedTemplateParameters(mouth).length);
        assertEquals(closedNames.size(), s.textureTemplateParameters().get(mouth).length);

        // a drag of the merged curve works in the closed state
        double[] q = closed.clone();
        q[closedNames.indexOf("w_middle")] += 0.01;
        s.setTemplateParameters(mouth, q);
        s.endDrag();
        double[] pos1 = m.positions().clone();

        // opening splits the merged curve in two equal ones: the shape does not change
        s.setTemplateOpen(mouth, true);
        assertTrue(s.isTemplateOpen(mouth));
        assertEquals(openNames, s.templateParameterNames(mouth));
        double[] reopened = s.templateParameters(mouth);
        assertEquals(reopened[openNames.indexOf("w_middle1")], reopened[openNames.indexOf("w_middle2")], 0.0);
        assertArrayEquals(pos1, m.positions(), 0.0, "opening alone leaves the mesh");

        // undo: the recorded open state restores mesh and UVs
        s.restoreTemplateState(before);
        assertArrayEquals(open, s.templateParameters(mouth), 0.0);
        assertTrue(maxDiff(pos0, m.positions()) < TOL_BACK_POS, "positions back: " + maxDiff(pos0, m.positions()));
        assertTrue(maxDiff(uv0, s.uvs()) < TOL_BACK_UV, "UVs back: " + maxDiff(uv0, s.uvs()));
    }

    @Test
    void aStateRecordedClosedIsRestoredClosed() {
        MappingSession s = fitted();
        String mouth = MappingSession.MOUTH;
        s.setTemplateOpen(mouth, false);
        TemplateState closed = s.templateState();
        double[] posClosed = s.mesh().positions().clone();
        s.setTemplateOpen(mouth, true);
        double[] p = s.templateParameters(mouth);
        p[s.templateParameterNames(mouth).indexOf("w_middle2")] -= 0.02;
        s.setTemplateParameters(mouth, p);
        s.endDrag();
        s.restoreTemplateState(closed);
        assertFalse(s.isTemplateOpen(mouth));
        assertTrue(maxDiff(posClosed, s.mesh().positions()) < TOL_BACK_POS);
    }

    @Test
    void eyesCannotBeClosed() {
        MappingSession s = fitted();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> s.setTemplateOpen(MappingSession.LEFT_EYE, false));
        assertTrue(e.getMessage().contains("only the mouth"), e.getMessage());
        assertTrue(s.isTemplateOpen(MappingSession.LEFT_EYE));
    }
}
