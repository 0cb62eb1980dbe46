package org.facefit.ui.edit;

/** {@link EditMode#VIEW}: the mouse belongs to the camera; Delete still removes the selection. */
final class IdleViewState extends EditState {
    IdleViewState(EditController c) { super(c); }

    @Override
    public void deleteSelection() { controller.deleteSelection(); }
}
