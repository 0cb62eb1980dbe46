package org.facefit.ui.scan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.scanner.FaceTextureRule;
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
    /**
     * face.png pixels between a texture point placed by the fit and where the scanner saw that point of the
     * simulated person: about a column (4° at 90 steps) for the fit's residual.
     */
    static final double TOL_PLACED_PX = 1.5;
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

    @Test
    void texturePointsArePlacedOnFacePngByTheFitAndUndoPutsThemBack() throws Exception {
        ScanSubject subject = Pty.subject();
        ScanAssembler.writeAll(subject.render(90, 72), dir);
        ProjectDocument doc = new ProjectDocument(Project.defaultProject());
        Map<Integer, TexturePoint> portrait = new java.util.LinkedHashMap<>();
        for (Correspondence c : doc.project().correspondences().all()) portrait.put(c.id(), c.texture());
        ScanFit.Outcome o = ScanFit.compute(doc.project(), dir, true, NO_CANCEL);
        assertEquals(portrait.size(), o.texturePoints().size(), o.texturePointsNote());
        FaceTextureRule rule = FaceTextureRule.read(dir);
        double worst = 0;
        int worstId = -1;
        for (Correspondence c : doc.project().correspondences().all()) {
            double[] truth = new double[3];
            double[] p = new double[3];
            c.mesh().position(subject.mesh(), p);
            subject.toScanner(p[0], p[1], p[2], truth, 0);
            double[] px = rule.facePixel(truth[0], truth[1], truth[2]);
            TexturePoint placed = o.texturePoints().get(c.id());
            double d = Math.hypot(placed.x() - px[0], placed.y() - px[1]);
            if (d > worst) {
                worst = d;
                worstId = c.id();
            }
        }
        assertTrue(worst <= TOL_PLACED_PX, "point " + worstId + " is " + worst + " px from where the scanner saw it");
        ScanFit.apply(o, doc, () -> { });
        for (Correspondence c : doc.project().correspondences().all()) assertEquals(o.texturePoints().get(c.id()), c.texture());
        doc.undo();
        for (Correspondence c : doc.project().correspondences().all()) assertEquals(portrait.get(c.id()), c.texture());
    }
}
