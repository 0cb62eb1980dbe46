package org.facefit.ui.paint;

import java.awt.image.BufferedImage;
import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.mesh.Mesh;

/**
 * Paint from photo as one step of the window's history: the view shows the painted face; undo brings back the
 * mesh and texture it showed before, redo the painting again.
 */
final class PaintedHeadEdit extends AbstractUndoableEdit {
    private final HeadView view;
    private final Mesh beforeMesh, afterMesh;
    private final BufferedImage beforeTexture, afterTexture;

    PaintedHeadEdit(HeadView view, Mesh afterMesh, BufferedImage afterTexture) {
        this.view = view;
        this.beforeMesh = view.mesh();
        this.beforeTexture = view.texture();
        this.afterMesh = afterMesh;
        this.afterTexture = afterTexture;
    }

    /** Shows the painting (the first time, before the edit joins the history). */
    void apply() {
        view.show(afterMesh, afterTexture);
    }

    @Override
    public void undo() {
        super.undo();
        view.show(beforeMesh, beforeTexture);
    }

    @Override
    public void redo() {
        super.redo();
        apply();
    }

    @Override
    public String getPresentationName() {
        return "paint from photo";
    }
}
