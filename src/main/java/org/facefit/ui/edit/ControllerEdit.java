package org.facefit.ui.edit;

import javax.swing.undo.AbstractUndoableEdit;

/**
 * An undoable edit of the editor's model that keeps the value before and after the gesture and
 * puts one of them back on undo or redo, then tells the controller (one edit per gesture, posted
 * on release). Undo and redo wait while slow mapping work runs in the background, and during a drag
 * (whose steps may run on the {@link DragWorker}), since either would race with the session. When
 * the window rebuilt the session (another texture shown), the edit
 * goes to the controller that replaced its own ({@link EditController#current()}), and waits while
 * there is none yet.
 *
 * @param <T> what the edit restores: a point, template parameters, a snapshot of correspondences
 */
abstract class ControllerEdit<T> extends AbstractUndoableEdit {
    private final EditController controller;
    private final T before;
    private final T after;

    ControllerEdit(EditController controller, T before, T after) {
        this.controller = controller;
        this.before = before;
        this.after = after;
    }

    /** Puts {@code value} into the model; {@code forward} is true on redo (value = after). */
    protected abstract void restore(T value, boolean forward);

    /** The live controller: the one this edit was made with, or the one that replaced it. */
    protected EditController controller() { return controller.current(); }

    protected T beforeValue() { return before; }
    protected T afterValue() { return after; }

    @Override
    public boolean canUndo() {
        return super.canUndo() && controller().isLive() && !controller().isBusy() && !controller().viewState().isDragging();
    }

    @Override
    public boolean canRedo() {
        return super.canRedo() && controller().isLive() && !controller().isBusy() && !controller().viewState().isDragging();
    }

    @Override
    public void undo() {
        super.undo();
        restore(before, false);
        controller().changed();
    }

    @Override
    public void redo() {
        super.redo();
        restore(after, true);
        controller().changed();
    }
}
