package org.facefit.ui.edit;

import java.awt.image.BufferedImage;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;

/**
 * One build of the editor's mapping session off the event thread: the session maps a <em>copy</em> of the mesh's rest
 * shape (the stored template parameters applied once), and the rendering texture of that mapping is made in the same
 * build ({@link RenderingTexture#prepare}), so nothing the 3D view draws changes until the editor shows the new head
 * and its texture together. Builds hold {@code lock} while they run (one at a time on two cores); a cancelled build
 * stops its untangle between optimiser steps. {@code done} gets the finished (or cancelled) build on the event thread.
 */
final class MappingBuild extends SwingWorker<SessionEditModel, Void> {
    private final Project project;
    private final Mesh rest;
    private final BufferedImage photo;
    private final Object lock;
    private final Consumer<MappingBuild> done;
    /** The rendering texture of the built mapping (null: the photo); written before {@code get()} returns. */
    private volatile BufferedImage filled;

    /** {@code rest}: the mesh's rest shape (not written); {@code photo}: the texture mapped, its size the session's. */
    MappingBuild(Project project, Mesh rest, BufferedImage photo, Object lock, Consumer<MappingBuild> done) {
        this.project = project;
        this.rest = rest;
        this.photo = photo;
        this.lock = lock;
        this.done = done;
    }

    @Override
    protected SessionEditModel doInBackground() {
        synchronized (lock) {
            if (isCancelled()) return null;
            MappingSession session = new MappingSession(project, rest.copy(), photo.getWidth(), photo.getHeight());
            session.setUntangleStop(this::isCancelled);
            SessionEditModel m = new SessionEditModel(session);
            if (isCancelled()) return null;
            session.setUntangleStop(null);
            filled = RenderingTexture.prepare(photo, session);
            return m;
        }
    }

    @Override
    protected void done() {
        done.accept(this);
    }

    /** The project mapped. */
    Project project() { return project; }

    /** The rest shape the build mapped a copy of. */
    Mesh rest() { return rest; }

    /** The photo mapped. */
    BufferedImage photo() { return photo; }

    /** The rendering texture made with the mapping, or null (the photo is shown until {@link RenderingTexture} fills). */
    BufferedImage filled() { return filled; }
}
