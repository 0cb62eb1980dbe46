package org.facefit.ui.edit;

import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.facefit.mesh.Mesh;
import org.facefit.render.CornerFrames;
import org.facefit.ui.view.GLView;

/**
 * The 3D view's side of a drag whose steps run on the {@link DragWorker}: interactive frames while it lasts, and the
 * head's live frames handed to the renderer after each step — only while the view shows the head. While it shows
 * something else in its place (a painting) the drag changes the head's mapping underneath, the view keeps what it
 * shows and the status line says so ({@link #UNDER_PAINTING}).
 */
final class DragFrames implements DragWorker.Hooks {
    /** The status line of a drag while the view shows a painting instead of the head. */
    static final String UNDER_PAINTING = "The painting stays shown: the drag changes the head's mapping underneath"
            + " (Craft → Remove painting shows the head)";

    private final GLView view;
    private final CornerFrames frames;
    private final Mesh head;
    private final BooleanSupplier headShown;
    private final Consumer<String> status;
    /** Whether this drag's frames are drawn (read on the worker). */
    private volatile boolean live;

    /** {@code head}: the session's mesh, which the worker owns during a drag. */
    DragFrames(GLView view, CornerFrames frames, Mesh head, BooleanSupplier headShown, Consumer<String> status) {
        this.view = view;
        this.frames = frames;
        this.head = head;
        this.headShown = headShown;
        this.status = status;
    }

    @Override
    public void begin() {
        JitWarmup.stop();
        live = headShown.getAsBoolean();
        if (live) view.setLiveFrames(frames);
        else status.accept(UNDER_PAINTING);
        view.scheduler().setInteractive(true);
    }

    @Override
    public void captured() {
        if (live) view.captureLive(frames, head);
    }

    @Override
    public void shown() {
        view.scheduler().requestFrame();
    }

    @Override
    public void end() {
        if (live) view.setLiveFrames(null);
        view.scheduler().setInteractive(false);
    }
}
