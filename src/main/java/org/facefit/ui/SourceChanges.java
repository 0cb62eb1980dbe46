package org.facefit.ui;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.Locale;
import javax.swing.JOptionPane;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.doc.ProjectSources;

/**
 * File → Open mesh… / Open texture… as changes of the project ({@link ProjectSources}): the
 * project's {@code mesh} / {@code texture} reference becomes the opened file, the document is
 * modified (title, unsaved-changes prompt, autosave) and the mapping session is rebuilt by the
 * editor when the window shows the new data. One undoable edit ({@link SourceEdit}) that joins the
 * history: the edits before it refer to the old mesh or texture, and undo reaches them only after this
 * one has brought that mesh or texture back (the editor's edits follow the rebuilt session,
 * {@code EditController#current()}). A mesh whose vertices or triangles differ from the project's asks
 * first, since its points' mesh ends become invalid. Event thread only.
 */
final class SourceChanges {
    /** What to do with the points when the new mesh is not the project's mesh. */
    enum MeshChoice { REATTACH, CLEAR, CANCEL }

    /** Asks about a mesh of another topology; tests inject the answer. */
    @FunctionalInterface
    interface MeshPrompt {
        MeshChoice ask(Component owner, String message);
    }

    private final MainWindow window;
    private MeshPrompt meshPrompt = SourceChanges::askMesh;

    SourceChanges(MainWindow window) {
        this.window = window;
    }

    void setMeshPrompt(MeshPrompt p) { meshPrompt = p; }

    private ProjectDocument doc() { return window.document(); }

    /**
     * A mesh was read from {@code file}: makes it the project's mesh as one undoable edit. Returns the line for the status bar, or null
     * when the user cancelled (nothing changed).
     */
    String meshOpened(Path file, Mesh neu) {
        Project p = doc().project();
        Mesh old = window.editTools().restMesh();
        SourceEdit.State before = SourceEdit.State.of(p, old, window.meshName(), window.photo(), window.textureName());
        String note = "";
        if (old != null && !p.correspondences().isEmpty() && !ProjectSources.sameTopology(old, neu)) {
            int n = p.correspondences().size();
            String msg = file.getFileName() + " has " + neu.vertexCount() + " vertices and " + neu.triangleCount()
                    + " triangles; the project's mesh has "
                    + old.vertexCount() + " and " + old.triangleCount() + ". The mesh ends of the project's " + n
                    + " points are not valid on it (a point needs both ends, so texture points alone cannot be kept).";
            switch (meshPrompt.ask(window, msg)) {
                case CANCEL -> { return null; }
                case REATTACH -> {
                    ProjectSources.reattachMeshPoints(p, old, neu);
                    note = "; " + n + " points re-attached to the nearest vertices";
                }
                case CLEAR -> {
                    ProjectSources.clearPoints(p);
                    note = "; its " + n + " points were cleared";
                }
            }
        }
        p.setMeshSource(ProjectSources.sourceFor(p, file));
        SourceEdit.State after = SourceEdit.State.of(p, neu.copy(), file.getFileName().toString(), before.texture(), before.textureName());
        doc().postEdit(new SourceEdit(window, "open mesh " + file.getFileName(), before, after, true));
        return "The project's mesh is now " + file.getFileName() + note + " (Undo brings the previous one back)";
    }

    /**
     * A texture was read from {@code file}: makes it the project's texture as one undoable edit. Texture points are
     * in pixels: on an image of another size than
     * the one shown they are scaled by the size ratio. Returns the line for the status bar.
     */
    String textureOpened(Path file, BufferedImage neu) {
        return textureOpened(file, neu, false);
    }

    /**
     * As {@link #textureOpened(Path, BufferedImage)}; {@code withMesh}: the texture of a mesh just opened (its MTL), which joins that
     * mesh's history.
     */
    String textureOpened(Path file, BufferedImage neu, boolean withMesh) {
        Project p = doc().project();
        BufferedImage old = window.photo();
        SourceEdit.State before = SourceEdit.State.of(p, window.editTools().restMesh(), window.meshName(), old, window.textureName());
        String note = "";
        if (old != null && !p.correspondences().isEmpty() && (old.getWidth() != neu.getWidth() || old.getHeight() != neu.getHeight())) {
            double sx = (double) neu.getWidth() / old.getWidth(), sy = (double) neu.getHeight() / old.getHeight();
            ProjectSources.scaleTexturePoints(p, sx, sy);
            note = String.format(Locale.ROOT, "; texture points scaled ×%.4g, ×%.4g to its size", sx, sy);
        }
        if (old != null && !p.correspondences().isEmpty() && !withMesh) note += "; " + window.editTools().workspace().offerAlignment();
        p.setTextureSource(ProjectSources.sourceFor(p, file));
        SourceEdit.State after = SourceEdit.State.of(p, before.mesh(), before.meshName(), neu, file.getFileName().toString());
        SourceEdit edit = new SourceEdit(window, "open texture " + file.getFileName(), before, after, false);
        doc().postEdit(edit);
        return "The project's texture is now " + file.getFileName() + note + " (Undo brings the previous one back)";
    }

    private static MeshChoice askMesh(Component owner, String message) {
        Object[] options = {"Re-attach to nearest vertices", "Clear all points", "Cancel"};
        int a = Dialogs.current().choose(owner, "Another mesh", "<html><body style='width:420px'>" + message
                        + "<br><br>Re-attach: each point's mesh end moves to the nearest vertex of the new mesh (right for a "
                        + "remeshed or subdivided copy of the same head). Clear: the project starts without points.</body></html>",
                options, 2, JOptionPane.WARNING_MESSAGE);
        return a == 0 ? MeshChoice.REATTACH : a == 1 ? MeshChoice.CLEAR : MeshChoice.CANCEL;
    }
}
