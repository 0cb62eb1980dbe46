package org.facefit.mapping;

import java.util.Collections;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import org.facefit.mapping.MappingSession.Listener;
import org.facefit.mapping.MappingSession.Stage;

/**
 * The durations of a session's stages (the last run of each) and the listeners told when a stage
 * is done. {@link #time} records a duration and tells the listeners, except for the stages that
 * enclose others (drag step, deform, end of drag, template fit, texture remap): those are told by
 * {@link #fire} once their whole work is done.
 */
final class StageClock {
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    private final EnumMap<Stage, Long> timings = new EnumMap<>(Stage.class);

    void addListener(Listener l) { listeners.add(Objects.requireNonNull(l)); }

    void removeListener(Listener l) { listeners.remove(l); }

    /** Records that {@code s} ran from {@code t0} to {@code t1} (System.nanoTime). */
    void time(Stage s, long t0, long t1) {
        timings.put(s, t1 - t0);
        if (s != Stage.DRAG_STEP && s != Stage.TEXTURE_REMAP && s != Stage.DEFORM && s != Stage.END_DRAG
                && s != Stage.FIT_TEMPLATES) {
            fire(s);
        }
    }

    /** Records that {@code s} ran from {@code t0} until now. */
    void timeSince(Stage s, long t0) { time(s, t0, System.nanoTime()); }

    /** Tells the listeners that {@code s} is done. */
    void fire(Stage s) {
        for (Listener l : listeners) l.stageDone(s);
    }

    /** A copy of the last duration of each stage, nanoseconds. */
    Map<Stage, Long> timings() { return Collections.unmodifiableMap(new EnumMap<>(timings)); }
}
