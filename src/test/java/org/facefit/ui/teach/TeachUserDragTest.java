package org.facefit.ui.teach;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import javax.imageio.ImageIO;
import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.project.Project;
import org.facefit.teach.Stage;
import org.facefit.teach.StageFile;
import org.facefit.teach.StageTable;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;
import org.facefit.ui.edit.SessionEditModel;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Stage 9 ("drag and remap") shows the project's own template drag, and the demo only when nothing was dragged. */
class TeachUserDragTest {
    /** Parameters go through the project file format as doubles: exact. */
    static final double TOL_PARAMETER = 1e-12;
    /** The fit of a fresh session on the same head reproduces the editor's fit (same data, same solver): round-off. */
    static final double TOL_FIT = 1e-12;
    /**
     * The user's changes (dm): far above the pipeline's DRAGGED_TOLERANCE. The middle curves are bound
     * to the mouth contour (they move the mesh); the outer lower lip is not fitted on the default
     * project (no outer contour) but is a parameter the user can change all the same.
     */
    static final double DRAG_MIDDLE = -0.015, DRAG_LOWER = 0.006;

    /** A project whose mouth was changed in the editor (stored in the project as the app does). */
    private static Project dragged(boolean close) {
        SessionEditModel model = SessionEditModel.of(Project.defaultProject(), EmbeddedData.genericHead(), 512, 512);
        String mouth = MappingSession.MOUTH;
        if (close) model.setOpen(mouth, false);
        List<String> names = model.template(mouth).parameterNames();
        double[] p = model.template(mouth).parameters();
        p[names.indexOf("w_lower")] += DRAG_LOWER;
        p[names.indexOf(close ? "w_middle" : "w_middle2")] += DRAG_MIDDLE;
        model.dragTemplate(mouth, p);
        model.endDrag();
        return model.session().project();
    }

    private static Optional<TeachData.Change> change(TeachData.Remap m, String parameter) {
        return m.changes().stream().filter(c -> c.template().equals(MappingSession.MOUTH) && c.parameter().equals(parameter)).findFirst();
    }

    @Test
    void stageNineShowsTheProjectsChangedMouthParameters(@TempDir Path dir) throws Exception {
        Project project = dragged(false);
        double lower = project.template(MappingSession.MOUTH).orElseThrow().parameters().get("w_lower");
        double middle2 = project.template(MappingSession.MOUTH).orElseThrow().parameters().get("w_middle2");
        TeachData d = TeachPipeline.compute(TeachPipeline.copyOf(project));
        TeachData.Remap m = d.remap();
        assertNotNull(m);
        assertFalse(m.demo(), "the user's drag, not the demo");
        assertEquals(MappingSession.MOUTH, m.template());
        assertEquals("w_middle2", m.parameter(), "the largest change is shown");
        assertEquals(middle2, m.after(), TOL_PARAMETER);
        assertEquals(middle2 - DRAG_MIDDLE, m.before(), TOL_FIT, "before = the fitted value");
        assertEquals(2, m.changes().size(), "exactly the two dragged parameters: " + m.changes());
        assertEquals(lower, change(m, "w_lower").orElseThrow().after(), TOL_PARAMETER);
        // the 'before' picture is the fitted (undeformed) head, the 'after' one the dragged head
        double moved = 0;
        for (int i = 0; i < d.positions().length; i++) moved = Math.max(moved, Math.abs(d.positions()[i] - m.positionsAfter()[i]));
        assertTrue(moved > 0.5 * Math.abs(DRAG_MIDDLE), "the head is deformed by the drag: " + moved);

        assertTrue(Stage.REMAP.html(d).contains("Your drag"), Stage.REMAP.html(d));
        assertFalse(Stage.REMAP.html(d).contains("Demo"));
        String csv = StageTable.of(Stage.REMAP, d).toCsv();
        assertTrue(csv.contains("source,fitted,project"), csv);
        assertTrue(csv.contains("mouth.w_middle2," + m.before() + "," + m.after()), csv);
        StageFile w = StageExporter.export(Stage.REMAP, d, dir);
        assertNotNull(ImageIO.read(w.png().toFile()));
        assertEquals(csv, Files.readString(w.csv()));
    }

    @Test
    void aClosedMouthIsShownAsClosed() throws Exception {
        TeachData d = TeachPipeline.compute(TeachPipeline.copyOf(dragged(true)));
        TeachData.Remap m = d.remap();
        assertFalse(m.demo());
        assertEquals(0, change(m, "open").orElseThrow().after(), 0.0);
        assertTrue(change(m, "w_middle").isPresent() && change(m, "w_lower").isPresent(), m.changes().toString());
        assertTrue(m.curvesAfter().size() == 4, "closed mouth: four curves");
        assertTrue(Stage.REMAP.html(d).contains("closed"));
    }

    @Test
    void withoutADragTheDemoSaysSo() throws Exception {
        TeachData d = TeachPipeline.compute(Project.defaultProject());
        TeachData.Remap m = d.remap();
        assertTrue(m.demo());
        assertEquals(1, m.changes().size());
        assertTrue(Stage.REMAP.html(d).contains("Demo") && Stage.REMAP.html(d).contains("nothing has been dragged"), Stage.REMAP.html(d));
        assertTrue(StageTable.of(Stage.REMAP, d).toCsv().contains("source,fitted,demo"));
    }
}
