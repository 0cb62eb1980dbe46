package org.facefit.ui.scan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.scanner.ScanAssembler;
import org.facefit.scanner.ScanSubject;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Fit head to scan on a simulated scan of a known person, applied to the document and undone. */
class ScanFitTest {
    /** The simulated person is the generic head scaled by these factors (width, height, depth). */
    static final double[] TRUE_SCALE = {1.05, 0.97, 1.02};
    /** Scale error allowed from a 90 × 72 cylindrical sampling and bounding-box start. */
    static final double TOL_SCALE = 0.03;

    @TempDir
    Path dir;

    static final LongTask.Progress NO_CANCEL = new LongTask.Progress() {
        @Override public void check() { }
        @Override public void update(double f, String s) { }
        @Override public boolean cancelRequested() { return false; }
    };

    @Test
    void fitRecoversTheScaleAndApplyIsOneUndoableEdit() throws Exception {
        ScanSubject subject = Pty.subject();
        ScanAssembler.writeAll(subject.render(90, 72), dir);
        ProjectDocument doc = new ProjectDocument(Project.defaultProject());
        ScanFit.Outcome o = ScanFit.compute(doc.project(), dir, true, NO_CANCEL);
        double[] s = o.result().transform().scale();
        for (int i = 0; i < 3; i++) {
            assertEquals(TRUE_SCALE[i], s[i] / ScanFit.UNIT_MM, TOL_SCALE, "axis " + i + ": " + o.summary());
        }
        assertTrue(o.summary().contains("rms"), o.summary());

        AtomicInteger reshown = new AtomicInteger();
        ScanFit.apply(o, doc, reshown::incrementAndGet);
        assertTrue(Files.exists(o.fittedObj()));
        assertEquals(MeshIO.read(o.fittedObj()).vertexCount(), o.result().fitted().vertexCount());
        assertEquals(o.fittedObj().toAbsolutePath().toString(), doc.project().meshSource());
        assertEquals(dir.resolve("face.png").toAbsolutePath().toString(), doc.project().textureSource());
        assertTrue(doc.isDirty());
        assertEquals(1, reshown.get());
        doc.undo();
        assertEquals(Project.EMBEDDED_HEAD, doc.project().meshSource());
        assertEquals(Project.EMBEDDED_PORTRAIT, doc.project().textureSource());
        assertEquals(2, reshown.get(), "undo shows the previous head again");
        assertTrue(!doc.isDirty());
        doc.redo();
        assertEquals(o.fittedObj().toAbsolutePath().toString(), doc.project().meshSource());
    }
}
