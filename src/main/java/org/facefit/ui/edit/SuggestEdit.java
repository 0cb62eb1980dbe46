package org.facefit.ui.edit;

import java.util.Map;
import org.facefit.correspond.Correspondence;

/** Edit → Suggest points as one undoable edit: the correspondences and the suggestion marks together. */
final class SuggestEdit extends ControllerEdit<SuggestEdit.State> {
    /** The points and which of them were suggested, at one moment. */
    record State(Snapshot points, Map<Integer, Correspondence> marks) {
        State {
            marks = Map.copyOf(marks);
        }
    }

    private final String name;

    SuggestEdit(String name, EditController controller, State before, State after) {
        super(controller, before, after);
        this.name = name;
    }

    @Override
    protected void restore(State value, boolean forward) {
        EditController c = controller();
        value.points().restoreInto(c.model());
        c.suggestions().restore(value.marks());
    }

    @Override
    public String getPresentationName() { return name; }
}
