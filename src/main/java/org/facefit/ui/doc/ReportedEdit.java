package org.facefit.ui.doc;

/** An undoable edit that says, for the status bar, what the project is like after it was undone or redone. */
public interface ReportedEdit {
    /** One line after undo, e.g. "Undone: open texture half.png — the texture is portrait.png again". */
    String afterUndo();

    /** One line after redo. */
    String afterRedo();
}
