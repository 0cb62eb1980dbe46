package org.facefit.ui.edit;

/**
 * One mode of a mouse controller (the Sweet Home 3D pattern): the controller forwards each event to
 * its current state, and a state may hand over to another with {@link EditController#setViewState}
 * or {@link EditController#setTextureState}. Coordinates are component pixels of the 3D view, or
 * texture pixels for the texture panel's states. {@code modifiers} are {@code InputEvent.*_DOWN_MASK} bits.
 * The defaults do nothing.
 */
public abstract class EditState {
    protected final EditController controller;

    protected EditState(EditController controller) {
        this.controller = controller;
    }

    /** Called when the state becomes current. */
    public void enter() { }

    /** Called when another state replaces this one. */
    public void exit() { }

    public void pressMouse(double x, double y, int clickCount, int modifiers) { }

    public void moveMouse(double x, double y, int modifiers) { }

    public void releaseMouse(double x, double y, int modifiers) { }

    /** Escape: a drag in progress is cancelled and the model restored. */
    public void escape() { }

    /** Delete key / context menu on the current selection. */
    public void deleteSelection() { }

    /** True while a button is held in this state (the camera must not react). */
    public boolean isDragging() { return false; }
}
