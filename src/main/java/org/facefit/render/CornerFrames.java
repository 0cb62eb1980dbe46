package org.facefit.render;

import java.util.ArrayDeque;
import org.facefit.mesh.Mesh;

/**
 * A hand-over of a changing mesh's per-corner arrays from the thread that owns the mesh (the editor's
 * drag worker) to the thread that draws (the event thread). The owner calls {@link #capture(Mesh)}
 * after each change; it fills a free {@link Frame} — positions, smooth normals and UVs, as
 * {@link CornerArrays} expands them — and publishes it as the newest. The renderer
 * ({@link SceneRenderer#setLiveFrames}) takes the newest frame when it draws and gives it back when
 * uploaded, so at most three frames exist, none is allocated again once the pool is warm, and the
 * drawing thread never reads a mesh that another thread is writing. A newer frame replaces one that
 * was never drawn (latest wins).
 *
 * <p>Thread-safe: {@code capture} on the owner, {@code take}/{@code recycle} on the drawing thread.
 */
public final class CornerFrames {
    /** One consistent set of per-corner arrays and the mesh versions they were filled at. */
    public static final class Frame {
        float[] positions, normals, texCoords;
        double[] vertexNormals;
        long positionsVersion, texCoordsVersion;
        boolean hasTexCoords;
        /** Indexed arrays (per {@link IndexedLayout} vertex) rather than per corner. */
        boolean indexed;
        IndexedLayout layout;

        /** GL vertices in this frame (#F·3 corners, or the layout's vertices when indexed). */
        public int vertexCount() { return positions == null ? 0 : positions.length / 3; }
    }

    private final ArrayDeque<Frame> free = new ArrayDeque<>();
    /** Which arrays the renderer draws now (it sets this as it draws); captures follow it. */
    private volatile boolean indexed = true;
    private IndexedLayout layout;
    private Frame latest;
    private int published;

    /** Fills a free frame from {@code mesh} (the caller owns the mesh now) and publishes it as the newest. */
    public void capture(Mesh mesh) {
        Frame f;
        synchronized (this) {
            f = free.poll();
        }
        if (f == null) f = new Frame();
        if (f.vertexNormals == null || f.vertexNormals.length != mesh.positions().length)
            f.vertexNormals = new double[mesh.positions().length];
        f.indexed = indexed;
        if (f.indexed) {
            layout = IndexedLayout.of(mesh, layout);
            f.layout = layout;
            f.positions = layout.positions(mesh, f.positions);
            f.normals = layout.normals(mesh, f.normals, f.vertexNormals);
            f.texCoords = layout.texCoords(mesh, f.texCoords);
        } else {
            f.layout = null;
            f.positions = CornerArrays.positions(mesh, f.positions);
            f.normals = CornerArrays.normals(mesh, f.normals, f.vertexNormals);
            f.texCoords = CornerArrays.texCoords(mesh, f.texCoords);
        }
        f.hasTexCoords = mesh.hasTexCoords();
        f.positionsVersion = mesh.positionsVersion();
        f.texCoordsVersion = mesh.texCoordsVersion();
        synchronized (this) {
            if (latest != null) free.push(latest);
            latest = f;
            published++;
        }
    }

    /** The newest frame not yet taken, or null; give it back with {@link #recycle} after uploading. */
    public synchronized Frame take() {
        Frame f = latest;
        latest = null;
        return f;
    }

    /** Returns a taken frame to the pool. */
    public synchronized void recycle(Frame f) {
        if (f != null) free.push(f);
    }

    void setIndexed(boolean on) { indexed = on; }

    /** Frames captured so far (tests, measurements). */
    public synchronized int publishedCount() { return published; }
}
