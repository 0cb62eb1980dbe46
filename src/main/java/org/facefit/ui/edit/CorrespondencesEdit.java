package org.facefit.ui.edit;

/** Adding or removing correspondences (and their place in the contours): restores a whole {@link Snapshot}. */
public final class CorrespondencesEdit extends ControllerEdit<Snapshot> {
    private final String name;

    public CorrespondencesEdit(String name, EditController controller, Snapshot before, Snapshot after) {
        super(controller, before, after);
        this.name = name;
    }

    @Override
    protected void restore(Snapshot value, boolean forward) { value.restoreInto(controller().model()); }

    @Override
    public String getPresentationName() { return name; }
}
