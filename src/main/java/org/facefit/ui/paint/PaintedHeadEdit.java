package org.facefit.ui.paint;

import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.project.Project;

/**
 * Paint from photo (or Remove painting) as one step of the window's history: the project's painting is replaced and the
 * view shows the new one (or the head); undo puts back the painting the project had before, and what the view showed.
 */
final class PaintedHeadEdit extends AbstractUndoableEdit {
    private final HeadView view;
    private final Project project;
    private final ShownPainting before, after;
    private final String name;

    /** {@code before}, {@code after}: the paintings, null for none. */
    PaintedHeadEdit(HeadView view, Project project, ShownPainting before, ShownPainting after, String name) {
        this.view = view;
        this.project = project;
        this.before = before;
        this.after = after;
        this.name = name;
    }

    /** Makes the change (the first time, before the edit joins the history). */
    void apply() {
        show(after);
    }

    private void show(ShownPainting s) {
        project.setPainting(s == null ? null : s.saved());
        if (s == null) view.showHead();
        else view.showPainted(s.mesh(), s.texture());
    }

    @Override
    public void undo() {
        super.undo();
        show(before);
    }

    @Override
    public void redo() {
        super.redo();
        apply();
    }

    @Override
    public String getPresentationName() {
        return name;
    }
}
