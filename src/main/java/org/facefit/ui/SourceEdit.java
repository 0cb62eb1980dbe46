package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.util.List;
import java.util.Map;
import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.project.TemplateSettings;
import org.facefit.ui.doc.ReportedEdit;

/**
 * File → Open mesh… / Open texture… as one undoable edit: the project's mesh and texture references,
 * its correspondences, contours and template settings (which the change may have scaled, re-attached
 * or cleared) before and after, and the mesh (rest shape) and image to show again. Undo and redo put
 * one state back and show its mesh and/or texture, which rebuilds the mapping session.
 */
final class SourceEdit extends AbstractUndoableEdit implements ReportedEdit {
    /** Everything the change touches. {@code mesh} is a rest-shape copy that is never shown itself. */
    record State(String meshSource, String textureSource, List<Correspondence> points, List<FeatureContour> contours,
                 Map<String, TemplateSettings> templates, Mesh mesh, String meshName, BufferedImage texture, String textureName) {

        static State of(Project p, Mesh rest, String meshName, BufferedImage texture, String textureName) {
            return new State(p.meshSource(), p.textureSource(), p.correspondences().all(), p.contours(), Map.copyOf(p.templates()),
                    rest, meshName, texture, textureName);
        }

        void applyTo(Project p) {
            p.setMeshSource(meshSource);
            p.setTextureSource(textureSource);
            p.correspondences().clear();
            for (Correspondence c : points) p.correspondences().add(c);
            for (FeatureContour c : p.contours()) p.removeContour(c.name());
            for (FeatureContour c : contours) p.setContour(c);
            for (String t : p.templates().keySet().toArray(String[]::new)) p.removeTemplate(t);
            templates.forEach(p::setTemplate);
        }
    }

    private final MainWindow window;
    private final String name;
    private final State before, after;
    private final boolean meshChanged;

    SourceEdit(MainWindow window, String name, State before, State after, boolean meshChanged) {
        this.window = window;
        this.name = name;
        this.before = before;
        this.after = after;
        this.meshChanged = meshChanged;
    }

    @Override
    public void undo() {
        super.undo();
        show(before);
    }

    @Override
    public void redo() {
        super.redo();
        show(after);
    }

    private void show(State s) {
        s.applyTo(window.document().project());
        if (s.texture() != null && !meshChanged) window.showTexture(s.texture(), s.textureName());
        if (meshChanged && s.mesh() != null) window.showMesh(s.mesh().copy(), s.meshName());
    }

    @Override
    public String getPresentationName() { return name; }

    @Override
    public String afterUndo() { return "Undone: " + name + " — " + what(before); }

    @Override
    public String afterRedo() { return "Redone: " + name + " — " + what(after); }

    private String what(State s) {
        return meshChanged ? "the mesh is " + s.meshName() + " again" : "the texture is " + s.textureName() + " again";
    }
}
