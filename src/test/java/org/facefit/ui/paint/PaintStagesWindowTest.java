package org.facefit.ui.paint;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.job.FacePaint;
import org.facefit.paint.job.FacePaints;
import org.facefit.paint.job.PaintExample;
import org.facefit.paint.job.PaintExamples;
import org.facefit.paint.job.PaintFace;
import org.facefit.paint.job.PaintSettings;
import org.facefit.paint.job.PaintedFace;
import org.facefit.paint.job.SavedPaintings;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.teach.paint.PaintStagePictures;
import org.facefit.ui.OnEdt;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Craft → Painting stages… on a painting the project brought (opened from a file, so not painted in this session): the
 * stages are painted again from the project's record in the background, and the stepper opens on them — the first
 * stage's picture the same as the stepper on the original painting shows; Cancel of the recomputation opens nothing.
 */
@Tag("window")
class PaintStagesWindowTest {
    static final long WAIT_S = 180;
    static final long SEED = 9;

    @TempDir
    Path dir;

    @Test
    void theStagesOfAnOpenedPaintingAreRecomputed() throws Exception {
        Dialogs.use(Dialogs.headless());
        Path photo = dir.resolve("example.png");
        ImageFiles.writePng(PaintExamples.photo(SEED), photo);
        PaintSettings s = PaintExamples.small(SEED);
        FacePaint painter = FacePaints.standard();
        PaintedFace original = painter.paint(PaintExample.read(photo), PaintFace.standard(), s, AnalogyMonitor.NONE);
        Project p = Project.defaultProject();
        p.setPainting(SavedPaintings.of(original, "example.png", "standard face", s, painter.describe()));
        Path file = dir.resolve("painted.facefit.json");
        ProjectIO.write(p, file);

        ProjectDocument doc = new ProjectDocument(Project.empty());
        List<String> status = new CopyOnWriteArrayList<>();
        PaintMenu menu = OnEdt.call(() -> new PaintMenu(null, new PaintDialogWindowTest.HeldView(), doc, status::add));
        OnEdt.call(() -> {
            doc.replace(ProjectIO.read(file), file, false);
            return null;
        });
        assertNull(OnEdt.call(menu::openStages), "the stepper waits for the recomputation");
        LongTask<?> task = OnEdt.call(menu::stagesTask);
        assertNotNull(task, "the stages are recomputed");
        assertTrue(task.awaitEnd(WAIT_S, TimeUnit.SECONDS), "the recomputation ended");
        assertEquals(LongTask.Outcome.SUCCEEDED, task.outcome(), task.message());
        PaintStepperDialog stepper = OnEdt.call(menu::stepper);
        assertNotNull(stepper, "the stepper opened");
        try {
            assertTrue(status.contains("Stages recomputed from the project: the same texture as saved"), status.toString());
            assertEquals(PaintStagePictures.count(original.components().size()), OnEdt.call(stepper::steps));
            PaintStepperDialog reference = OnEdt.call(() -> new PaintStepperDialog(null, original));
            try {
                for (int step : new int[] {0, 3, OnEdt.call(stepper::steps) - 1}) {
                    int[] want = OnEdt.call(() -> {
                        reference.show(step);
                        return pixels(reference.pictureImage());
                    });
                    assertArrayEquals(want, OnEdt.call(() -> {
                        stepper.show(step);
                        return pixels(stepper.pictureImage());
                    }), "stage " + step + "'s picture");
                }
            } finally {
                OnEdt.call(() -> {
                    reference.dispose();
                    return null;
                });
            }
            // Shown again: the stages are kept for this painting now, no second recomputation.
            PaintStepperDialog again = OnEdt.call(menu::openStages);
            assertNotNull(again, "the recomputed stages are kept");
            OnEdt.call(() -> {
                again.dispose();
                return null;
            });
        } finally {
            OnEdt.call(() -> {
                stepper.dispose();
                return null;
            });
        }

        // In another document: Cancel ends the recomputation and opens nothing.
        ProjectDocument doc2 = new ProjectDocument(Project.empty());
        PaintMenu menu2 = OnEdt.call(() -> new PaintMenu(null, new PaintDialogWindowTest.HeldView(), doc2, status::add));
        LongTask<?> cancelled = OnEdt.call(() -> {
            doc2.replace(ProjectIO.read(file), file, false);
            menu2.openStages();
            menu2.stagesTask().cancel();
            return menu2.stagesTask();
        });
        assertTrue(cancelled.awaitEnd(WAIT_S, TimeUnit.SECONDS));
        assertEquals(LongTask.Outcome.CANCELLED, cancelled.outcome(), cancelled.message());
        assertNull(OnEdt.call(menu2::stepper), "no stepper after Cancel");
    }

    static int[] pixels(BufferedImage img) {
        return img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
    }
}
