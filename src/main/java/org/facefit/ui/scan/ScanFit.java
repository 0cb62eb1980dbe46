package org.facefit.ui.scan;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.scanner.FaceTextureRule;
import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.data.EmbeddedData;
import org.facefit.fit.HeadScanFit;
import org.facefit.fit.ScanLandmarks;
import org.facefit.fit.Icp;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.scanner.PointCloudFiles;
import org.facefit.scanner.ScanAssembler;
import org.facefit.scanner.ScanStore;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;

/**
 * Fit head to scan: the project's head is scaled onto a scan folder's point cloud
 * ({@link HeadScanFit}: landmarks or bounding boxes, then ICP — Umeyama 1991 for each similarity
 * step), and applied to the project as one undoable edit: the mesh becomes the fitted head (written
 * as {@code fitted-head.obj} in the scan folder) and the texture the scan's {@code face.png}. The
 * project's texture points move onto {@code face.png} by the same alignment: each point's mesh end
 * on the fitted head, in the scanner's frame, goes through the scan's cylindrical rule
 * ({@link FaceTextureRule}) — the pixel of face.png that the scanner saw there. When that is not
 * possible (no scan.json, a point off face.png) the points stay and the outcome says why.
 */
public final class ScanFit {
    /** Millimetres per head unit (the head is in decimetres). */
    public static final double UNIT_MM = 100;

    /** The fit, ready to apply. */
    public record Outcome(HeadScanFit.Result result, Path scanDir, Path fittedObj, Path faceTexture,
                          Map<Integer, TexturePoint> texturePoints, String texturePointsNote) {
        /** Residuals and scales, one line each, for the operator. */
        public String summary() {
            double[] s = result.transform().scale();
            return String.format("Start: %s; %d ICP iterations%nScale (width, height, depth): %.4f  %.4f  %.4f%n"
                            + "Residuals: rms %.2f mm, median %.2f mm, max %.2f mm; %.0f %% of the vertices within the inlier distance",
                    result.initialisation(), result.iterations(), s[0] / UNIT_MM, s[1] / UNIT_MM, s[2] / UNIT_MM,
                    result.residuals().rms(), result.residuals().median(), result.residuals().max(),
                    100 * result.residuals().inlierFraction());
        }
    }

    private ScanFit() {
    }

    /** The work (checks for Cancel between stages): assemble if needed, read the cloud and the head, fit. */
    public static Outcome compute(Project project, Path scanDir, boolean anisotropic, LongTask.Progress progress) throws Exception {
        progress.update(-1, "Reading the scan…");
        Path ply = scanDir.resolve("points.ply");
        if (!Files.exists(ply)) {
            if (!ScanStore.exists(scanDir)) throw new IOException(scanDir + " holds no scan (no points.ply, no manifest.json)");
            ScanStore store = ScanStore.open(scanDir);
            if (store.missingSteps().length > 0) {
                throw new IOException("the scan in " + scanDir + " is partial (" + store.completeCount() + " of " + store.steps()
                        + " steps): resume it first");
            }
            ScanAssembler.writeAll(ScanAssembler.assemble(store), scanDir);
        }
        double[] points = PointCloudFiles.read(ply);
        if (points.length < 30) throw new IOException(ply + " has only " + points.length / 3 + " points");
        progress.check();
        progress.update(-1, "Reading the head…");
        Mesh head = Project.isEmbedded(project.meshSource()) ? EmbeddedData.genericHead()
                : MeshIO.read(project.resolve(project.meshSource()));
        Map<String, double[]> landmarks = null;
        Path lm = scanDir.resolve("landmarks.json");
        if (Files.exists(lm) && head.vertexCount() == EmbeddedData.genericHead().vertexCount()) landmarks = ScanLandmarks.read(lm);
        progress.check();
        progress.update(-1, "Fitting (ICP)…");
        HeadScanFit.Result r = HeadScanFit.fit(head, points, landmarks, anisotropic, Icp.Config.DEFAULT, UNIT_MM);
        progress.check();
        Path face = scanDir.resolve("face.png");
        Map<Integer, TexturePoint> moved = null;
        String note;
        if (!Files.exists(face)) note = "the scan has no face.png: the texture and its points stay as they were";
        else if (project.correspondences().isEmpty()) note = "the project has no points to place on face.png";
        else {
            try {
                moved = placeOnFace(project, r.fitted(), FaceTextureRule.read(scanDir));
                note = moved.size() + " texture points placed on face.png by the fit";
            } catch (IOException | IllegalArgumentException e) {
                note = "the texture points could not be placed on face.png (" + e.getMessage() + "): re-place them";
            }
        }
        return new Outcome(r, scanDir, scanDir.resolve("fitted-head.obj"), Files.exists(face) ? face : null, moved, note);
    }

    /**
     * Each point's mesh end on the fitted head (head units, scanner frame once × {@link #UNIT_MM}) as a pixel of
     * face.png; an IllegalArgumentException naming the first point that falls off the image.
     */
    static Map<Integer, TexturePoint> placeOnFace(Project project, Mesh fitted, FaceTextureRule rule) {
        Map<Integer, TexturePoint> out = new LinkedHashMap<>();
        double[] p = new double[3];
        for (Correspondence c : project.correspondences().all()) {
            if (!c.mesh().isValidFor(fitted)) throw new IllegalArgumentException("point " + c.id() + " is not on the fitted head");
            c.mesh().position(fitted, p);
            double[] px = rule.facePixel(p[0] * UNIT_MM, p[1] * UNIT_MM, p[2] * UNIT_MM);
            if (!rule.insideFace(px)) {
                throw new IllegalArgumentException(String.format("point %d lands at (%.1f, %.1f), off the %d × %d face.png",
                        c.id(), px[0], px[1], rule.faceWidth(), rule.faceHeight()));
            }
            out.put(c.id(), new TexturePoint(px[0], px[1]));
        }
        return out;
    }

    /**
     * Writes the fitted head and applies it to the document as one undoable edit ("Undo fit head to
     * scan" brings back the previous mesh and texture). {@code reshow} shows the project's sources again.
     */
    public static void apply(Outcome o, ProjectDocument doc, Runnable reshow) throws IOException {
        MeshIO.write(o.result().fitted(), o.fittedObj());
        Project p = doc.project();
        String oldMesh = p.meshSource(), oldTexture = p.textureSource();
        Map<Integer, TexturePoint> oldPoints = new LinkedHashMap<>();
        for (Correspondence c : p.correspondences().all()) oldPoints.put(c.id(), c.texture());
        Map<Integer, TexturePoint> newPoints = o.faceTexture() != null && o.texturePoints() != null ? o.texturePoints() : oldPoints;
        String newMesh = o.fittedObj().toAbsolutePath().toString();
        String newTexture = o.faceTexture() != null ? o.faceTexture().toAbsolutePath().toString() : oldTexture;
        p.setMeshSource(newMesh);
        p.setTextureSource(newTexture);
        movePoints(p, newPoints);
        doc.postEdit(new AbstractUndoableEdit() {
            @Override
            public void undo() {
                super.undo();
                p.setMeshSource(oldMesh);
                p.setTextureSource(oldTexture);
                movePoints(p, oldPoints);
                reshow.run();
            }

            @Override
            public void redo() {
                super.redo();
                p.setMeshSource(newMesh);
                p.setTextureSource(newTexture);
                movePoints(p, newPoints);
                reshow.run();
            }

            @Override
            public String getPresentationName() {
                return "fit head to scan";
            }
        });
        reshow.run();
    }

    private static void movePoints(Project p, Map<Integer, TexturePoint> points) {
        points.forEach((id, t) -> { if (p.correspondences().contains(id)) p.correspondences().moveTexturePoint(id, t); });
    }
}
