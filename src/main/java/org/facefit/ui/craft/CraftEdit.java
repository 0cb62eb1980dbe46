package org.facefit.ui.craft;

import javax.swing.undo.AbstractUndoableEdit;
import javax.swing.undo.CannotRedoException;
import javax.swing.undo.CannotUndoException;
import org.facefit.craft.CraftSession;

/**
 * One craft gesture (a pull, a reset) in the document's history: undoing it undoes the session's
 * last gesture, which restores the face bit for bit ({@link CraftSession#undo}); {@code changed}
 * then shows the face and stores it in the project.
 */
final class CraftEdit extends AbstractUndoableEdit {
    private final CraftSession session;
    private final String name;
    private final Runnable changed;

    CraftEdit(CraftSession session, String name, Runnable changed) {
        this.session = session;
        this.name = name;
        this.changed = changed;
    }

    @Override
    public boolean canUndo() { return super.canUndo() && session.canUndo(); }

    @Override
    public boolean canRedo() { return super.canRedo() && session.canRedo(); }

    @Override
    public void undo() throws CannotUndoException {
        if (!session.canUndo()) throw new CannotUndoException();
        super.undo();
        session.undo();
        changed.run();
    }

    @Override
    public void redo() throws CannotRedoException {
        if (!session.canRedo()) throw new CannotRedoException();
        super.redo();
        session.redo();
        changed.run();
    }

    @Override
    public String getPresentationName() { return name; }
}
