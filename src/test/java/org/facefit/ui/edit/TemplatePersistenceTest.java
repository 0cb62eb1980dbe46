package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A template change is written into the project, so a saved and reopened project keeps it. */
class TemplatePersistenceTest {
    private static final int TEXTURE = 512;
    /** Parameters are stored as JSON doubles: they come back exactly. */
    private static final double TOL_PARAMETER = 1e-12;
    /** Mesh positions after re-applying the same parameters on a fresh head (same deformation, same solver). */
    private static final double TOL_POSITION = 1e-9;

    @Test
    void draggedTemplateSurvivesSaveAndReopen(@TempDir Path dir) throws Exception {
        SessionEditModel model = SessionEditModel.of(Project.defaultProject(), EmbeddedData.genericHead(), TEXTURE, TEXTURE);
        String mouth = model.session().templateNames().get(0);
        double[] fitted = model.session().templateParameters(mouth);
        double[] changed = fitted.clone();
        int w = model.session().templateParameterNames(mouth).indexOf("w_middle1");
        assertTrue(w >= 0, "the mouth has w_middle1");
        changed[w] += 0.02;
        model.dragTemplate(mouth, changed);
        model.endDrag();
        double[] applied = model.session().templateParameters(mouth);
        assertNotEquals(fitted[w], applied[w]);

        Path file = dir.resolve("p.facefit.json");
        ProjectIO.write(model.session().project(), file);
        SessionEditModel reopened = SessionEditModel.of(ProjectIO.read(file), EmbeddedData.genericHead(), TEXTURE, TEXTURE);

        assertArrayEquals(applied, reopened.session().templateParameters(mouth), TOL_PARAMETER);
        assertArrayEquals(model.mesh().positions(), reopened.mesh().positions(), TOL_POSITION);
    }

    @Test
    void closedMouthSurvivesSaveAndReopen(@TempDir Path dir) throws Exception {
        SessionEditModel model = SessionEditModel.of(Project.defaultProject(), EmbeddedData.genericHead(), TEXTURE, TEXTURE);
        String mouth = model.session().templateNames().get(0);
        model.setOpen(mouth, false);
        double[] p = model.template(mouth).parameters();
        p[model.template(mouth).parameterNames().indexOf("w_middle")] += 0.01;
        model.setTemplate(mouth, p);
        assertFalse(model.session().project().template(mouth).orElseThrow().open(), "the project records the closed state");

        Path file = dir.resolve("closed.facefit.json");
        ProjectIO.write(model.session().project(), file);
        assertTrue(java.nio.file.Files.readString(file).contains("\"open\" : false"), "templates.mouth.open is written");
        Project read = ProjectIO.read(file);
        assertFalse(read.template(mouth).orElseThrow().open());
        SessionEditModel reopened = SessionEditModel.of(read, EmbeddedData.genericHead(), TEXTURE, TEXTURE);

        assertFalse(reopened.isOpen(mouth), "reopened closed");
        assertEquals(model.template(mouth).parameterNames(), reopened.template(mouth).parameterNames());
        assertArrayEquals(p, reopened.session().templateParameters(mouth), TOL_PARAMETER);
        assertArrayEquals(model.mesh().positions(), reopened.mesh().positions(), TOL_POSITION);
    }
}
