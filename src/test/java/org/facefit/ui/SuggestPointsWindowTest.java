package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Path;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Edit → Suggest points in the real window (Xvfb) on the default project, real models: every texture
 * point is placed from the photo's landmarks as one undoable edit (near the checked points), and
 * Undo puts every point back exactly.
 */
@Tag("window")
class SuggestPointsWindowTest {
    /** Suggested against the default project's checked points, 512² portrait: mean, pixels. */
    static final double MEAN_PX = 2.0;

    @TempDir
    Path dir;

    @Test
    void suggestIsOneUndoableEdit() throws Exception {
        Dialogs.use(Dialogs.headless());
        System.setProperty("facefit.recoveryDir", dir.resolve("recovery").toString());
        MainWindow w = FaceFitApp.open(List.of());
        try {
            SourceChangesWindowTest.session(w);
            List<Correspondence> before = SourceChangesWindowTest.edt(() -> w.editTools().controller().model().correspondences().all());
            LongTask<?> task = SourceChangesWindowTest.edt(() -> w.suggestPoints().run());
            assertNotNull(task, "the task started");
            SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(
                    () -> task.outcome() != LongTask.Outcome.RUNNING && w.document().canUndo()), "the suggestion");
            assertEquals(LongTask.Outcome.SUCCEEDED, SourceChangesWindowTest.edt(task::outcome));
            assertEquals("Undo Suggest points", SourceChangesWindowTest.edt(() -> w.document().undoPresentationName()));
            List<Correspondence> after = SourceChangesWindowTest.edt(() -> w.editTools().controller().model().correspondences().all());
            double sum = 0;
            int moved = 0;
            for (int i = 0; i < before.size(); i++) {
                double d = Math.hypot(after.get(i).texture().x() - before.get(i).texture().x(),
                        after.get(i).texture().y() - before.get(i).texture().y());
                sum += d;
                if (d > 0) moved++;
            }
            assertEquals(before.size(), moved, "every named point was placed");
            assertTrue(sum / before.size() <= MEAN_PX, "mean " + sum / before.size() + " px");
            SourceChangesWindowTest.edt(() -> { w.document().undo(); return null; });
            SourceChangesWindowTest.waitUntil(() -> SourceChangesWindowTest.on(
                    () -> w.editTools().controller().model().correspondences().all().equals(before)), "undo");
        } finally {
            MainWindowFixture.dispose(w);
        }
    }
}
