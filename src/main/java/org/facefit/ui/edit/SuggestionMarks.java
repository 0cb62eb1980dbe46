package org.facefit.ui.edit;

import java.util.Collection;
import java.util.HashMap;
import java.util.Map;
import org.facefit.correspond.Correspondence;

/**
 * Which feature points still sit where a suggestion put them (Edit → Suggest points, File → New from
 * photo…; docs/landmarks-suggest.md): the views draw those differently until the operator has looked
 * at them. A point counts as <em>suggested</em> while both its ends are exactly where the suggestion
 * left them; moving either end (a drag, a click, the point set, the table) ends that, and undoing the
 * move brings it back. A point that was suggested and then moved is <em>corrected</em>: a later
 * suggestion keeps it unless asked to replace every point.
 *
 * <p>Session state of the window, not saved in the project file; whoever changes the marks repaints
 * the views ({@link EditController#changed()}). Event thread only.
 */
public final class SuggestionMarks {
    private Map<Integer, Correspondence> marks = Map.of();

    /** Whether {@code c} is exactly where its suggestion put it. */
    public boolean isSuggested(Correspondence c) {
        Correspondence m = marks.get(c.id());
        return m != null && m.mesh().equals(c.mesh()) && m.texture().equals(c.texture());
    }

    /** Whether {@code c} was suggested and has been moved since. */
    public boolean isCorrected(Correspondence c) {
        return marks.containsKey(c.id()) && !isSuggested(c);
    }

    /** How many of {@code all} are suggested and untouched. */
    public int suggestedCount(Collection<Correspondence> all) {
        int n = 0;
        for (Correspondence c : all) if (isSuggested(c)) n++;
        return n;
    }

    /** How many of {@code all} were suggested and then moved. */
    public int correctedCount(Collection<Correspondence> all) {
        int n = 0;
        for (Correspondence c : all) if (isCorrected(c)) n++;
        return n;
    }

    /** The marks (id → the correspondence as suggested), for undo. */
    public Map<Integer, Correspondence> state() { return marks; }

    /** Puts back marks taken with {@link #state()}. */
    public void restore(Map<Integer, Correspondence> state) {
        marks = Map.copyOf(state);
    }

    /** Every one of {@code points} suggested, as it is now; earlier marks dropped. */
    public void markAll(Collection<Correspondence> points) {
        Map<Integer, Correspondence> m = new HashMap<>();
        for (Correspondence c : points) m.put(c.id(), c);
        restore(m);
    }

    /** No point suggested (another project was opened). */
    public void clear() { restore(Map.of()); }
}
