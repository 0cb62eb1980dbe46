package org.facefit.ui.edit;

import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;

/** An {@link EditSink} on a plain {@link UndoManager} (tests, or an app without a document). */
public final class LocalUndo implements EditSink {
    private final UndoManager manager = new UndoManager();
    private int posted;

    @Override
    public void post(UndoableEdit edit) {
        manager.addEdit(edit);
        posted++;
    }

    public UndoManager manager() { return manager; }

    /** How many edits have been posted (tests: exactly one per drag). */
    public int postedCount() { return posted; }
}
