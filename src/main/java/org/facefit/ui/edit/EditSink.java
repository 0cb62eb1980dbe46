package org.facefit.ui.edit;

import javax.swing.undo.UndoableEdit;

/**
 * Where finished edits go: the document's undo manager ({@code ui.doc.ProjectDocument}) in the app,
 * {@link LocalUndo} in tests.
 */
@FunctionalInterface
public interface EditSink {
    void post(UndoableEdit edit);
}
