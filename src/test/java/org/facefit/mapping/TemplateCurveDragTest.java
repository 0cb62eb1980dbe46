package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.project.TemplateSettings;
import org.facefit.template.MouthTemplate;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Every curve of the default project's templates (FaceFit paper §4.4, Fig. 6: five mouth curves, two
 * per eye) is bound to mesh vertices: dragging its w or h moves the mesh and remaps the texture, and
 * a project's stored parameter for it is applied ({@link ProjectTemplates#apply}).
 */
class TemplateCurveDragTest {
    /** The drag: added to w or h (dm; the mouth is 5 dm wide, an eye 2.3 dm). */
    static final double STEP = 0.02;
    /** A bound curve's vertices follow its drag: at least this fraction of the step. */
    static final double MIN_MOVE_FRACTION = 0.5;
    /** The texture is remapped: some UV changes by at least a tenth of a texel of the 512² portrait. */
    static final double MIN_UV_CHANGE = 0.1 / 512;

    private static MappingSession session;
    private static double[] pos0, uv0;

    @BeforeAll
    static void fit() {
        session = new MappingSession(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512).untangle(false);
        session.solve();
        session.fitTemplates();
        pos0 = session.mesh().positions().clone();
        uv0 = session.uvs();
    }

    static Stream<Arguments> curves() {
        List<Arguments> out = new ArrayList<>();
        for (String t : List.of(MappingSession.MOUTH, MappingSession.LEFT_EYE, MappingSession.RIGHT_EYE)) {
            for (String c : session().template(t).curveNames()) {
                out.add(Arguments.of(t, "w_" + c));
                out.add(Arguments.of(t, "h_" + c));
            }
        }
        return out.stream();
    }

    private static MappingSession session() {
        if (session == null) fit();
        return session;
    }

    private static double maxDiff(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
        return m;
    }

    @Test
    void sevenCurvesFiveOfThemTheMouths() {
        assertEquals(List.of(MouthTemplate.UPPER1, MouthTemplate.UPPER2, MouthTemplate.MIDDLE1, MouthTemplate.MIDDLE2, MouthTemplate.LOWER),
                session().template(MappingSession.MOUTH).curveNames());
        int n = 0;
        for (String t : session().templateNames()) n += session().template(t).curveNames().size();
        assertEquals(9, n, "5 mouth curves and 2 per eye");
    }

    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("curves")
    void dragMovesTheMeshAndTheUvs(String template, String parameter) {
        MappingSession s = session();
        TemplateState start = s.templateState();
        try {
            double[] p = s.templateParameters(template);
            p[s.templateParameterNames(template).indexOf(parameter)] += STEP;
            s.setTemplateParameters(template, p);
            s.endDrag();
            Mesh m = s.mesh();
            double moved = maxDiff(pos0, m.positions()), remapped = maxDiff(uv0, s.uvs());
            assertTrue(moved >= MIN_MOVE_FRACTION * STEP, template + " " + parameter + " moves the mesh: " + moved);
            assertTrue(remapped >= MIN_UV_CHANGE, template + " " + parameter + " remaps the texture: " + remapped);
        } finally {
            s.restoreTemplateState(start);
            s.endDrag();
        }
    }

    @ParameterizedTest(name = "{0} {1}")
    @MethodSource("curves")
    void storedParameterIsApplied(String template, String parameter) {
        Project project = Project.defaultProject();
        MappingSession s = new MappingSession(project, EmbeddedData.genericHead(), 512, 512).untangle(false);
        s.solve();
        s.fitTemplates();
        int i = s.templateParameterNames(template).indexOf(parameter);
        double value = s.fittedTemplateParameters(template)[i] + STEP;
        double[] before = s.mesh().positions().clone();
        project.setTemplate(template, new TemplateSettings(true, Map.of(parameter, value)));
        assertTrue(ProjectTemplates.apply(s));
        assertEquals(value, s.templateParameters(template)[i], 0.0, "stored value applied exactly");
        assertTrue(maxDiff(before, s.mesh().positions()) >= MIN_MOVE_FRACTION * STEP, parameter + " moves the mesh");
    }
}
