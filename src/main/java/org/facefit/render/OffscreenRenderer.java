package org.facefit.render;

import java.awt.image.BufferedImage;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.lwjgl.opengl.GL11C;

/**
 * Renders images with no display: an {@link OffscreenContext}, a {@link SceneRenderer} and a
 * {@link RenderTarget} of the requested size. For the {@code render} command, golden-image tests and
 * benchmarks. Use it on one thread; close it when done.
 *
 * <p>Calling order: 1. {@code new OffscreenRenderer()} 2. configure {@link #scene()} 3. {@link #render}
 * any number of times 4. {@link #close()}.
 */
public final class OffscreenRenderer implements AutoCloseable {
    /** MSAA samples of {@link #render}: smooth edges, and less sensitivity to sub-pixel differences. */
    public static final int DEFAULT_SAMPLES = 4;

    private final OffscreenContext context;
    private final SceneRenderer scene = new SceneRenderer();
    private final int samples;
    private RenderTarget target;

    /** @throws GlUnavailableException when no offscreen OpenGL 3.3 core context can be had */
    public OffscreenRenderer() {
        this(DEFAULT_SAMPLES);
    }

    public OffscreenRenderer(int samples) {
        this.samples = samples;
        context = OffscreenContext.create();
        try {
            scene.init();
        } catch (RuntimeException e) {
            context.close();
            throw e;
        }
    }

    public SceneRenderer scene() {
        return scene;
    }

    public OffscreenContext context() {
        return context;
    }

    /** The target of the given size, reallocated when the size changes; bound on return. */
    public RenderTarget target(int width, int height) {
        if (target == null || target.width() != width || target.height() != height) {
            if (target != null) target.dispose();
            target = new RenderTarget(width, height, samples);
        }
        target.bind();
        return target;
    }

    /** Draws one frame and waits for it ({@code glFinish}), without reading it back. */
    public void draw(Camera camera, int width, int height) {
        target(width, height);
        scene.render(camera, width, height);
        GL11C.glFinish();
    }

    /** Draws one frame and reads it back (row 0 at the top). */
    public InterleavedU8 render(Camera camera, int width, int height) {
        RenderTarget t = target(width, height);
        scene.render(camera, width, height);
        return t.readRgbImage();
    }

    /** {@link #render(Camera, int, int)} as an AWT image. */
    public BufferedImage renderBuffered(Camera camera, int width, int height) {
        RenderTarget t = target(width, height);
        scene.render(camera, width, height);
        return t.readImage();
    }

    /**
     * One image of {@code mesh} from a preset view, fitted to the mesh.
     *
     * @param texture may be {@code null}; used in {@link SceneRenderer.Mode#TEXTURED}
     */
    public static InterleavedU8 render(Mesh mesh, InterleavedU8 texture, Camera.Preset preset,
                                       SceneRenderer.Mode mode, boolean wireOverlay, int width, int height) {
        return render(mesh, texture, new Camera().preset(preset).fit(Bounds.of(mesh), width, height), mode, wireOverlay, width, height);
    }

    /** One image of {@code mesh} through {@code camera}. */
    public static InterleavedU8 render(Mesh mesh, InterleavedU8 texture, Camera camera,
                                       SceneRenderer.Mode mode, boolean wireOverlay, int width, int height) {
        try (OffscreenRenderer r = new OffscreenRenderer()) {
            r.scene.setMesh(mesh);
            r.scene.setTexture(texture);
            r.scene.setMode(mode);
            r.scene.setWireframeOverlay(wireOverlay);
            return r.render(camera, width, height);
        }
    }

    @Override
    public void close() {
        try {
            if (target != null) target.dispose();
            scene.dispose();
        } finally {
            target = null;
            context.close();
        }
    }
}
