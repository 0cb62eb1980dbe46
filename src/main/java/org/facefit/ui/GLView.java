package org.facefit.ui;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.GraphicsConfiguration;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.render.Camera;
import org.facefit.render.SceneRenderer;
import org.lwjgl.opengl.GL;
import org.lwjgl.opengl.awt.AWTGLCanvas;
import org.lwjgl.opengl.awt.GLData;
import org.lwjgl.system.MemoryUtil;

/**
 * The 3D view: an OpenGL 3.3 core canvas drawn on demand. Nothing draws in a loop; every change
 * (mesh, texture, mode, camera) calls {@link #repaint()}, and AWT's paint calls {@link #render()}.
 * The framebuffer is sized from the component size times the screen's scale factors, so HiDPI screens
 * get full-resolution pixels. Drawing is the shared {@link SceneRenderer}; the camera is a
 * {@link Camera}. All methods are for the event thread.
 */
public final class GLView extends AWTGLCanvas {
    /** The fitted bounding sphere is loose around a head; come this much closer after a fit. */
    static final double FIT_TIGHTEN = 0.8;
    private SceneRenderer renderer = new SceneRenderer();
    private boolean rendererDisposed;
    private int backgroundTop = Theme.LIGHT.viewTop, backgroundBottom = Theme.LIGHT.viewBottom;
    private final Camera camera = new Camera();
    private Bounds bounds;
    private final AtomicInteger paints = new AtomicInteger();
    private final CountDownLatch firstPaint = new CountDownLatch(1);
    private ViewMode mode = ViewMode.TEXTURED;
    private boolean edgeOverlay;
    private Mesh mesh;
    private BufferedImage texture;
    private String glRenderer = "(not yet initialised)";
    private Consumer<String> glInfoListener = s -> { };
    private Consumer<String> errorListener = s -> { };
    private Runnable firstPaintListener = () -> { };
    private boolean multisampleFallbackTried;
    private boolean failed;
    private java.util.function.Predicate<java.awt.event.MouseEvent> cameraFilter = e -> true;
    private volatile long lastFrameNanos, lastPaintNanos;
    /** Per-pass frame timing while measuring, else null (see {@link #setPassTimes}). */
    private org.facefit.render.PassTimes passTimes;

    /** Multisampling of a frame at rest: the view's own offscreen framebuffer, resolved into the canvas. */
    static final int SAMPLES = 4;
    /**
     * During an interaction ({@link #setInteractive}) the surface is drawn at this fraction of the
     * resolution and magnified, without multisampling (on a software renderer, llvmpipe, 4× MSAA costs
     * 2–3× per frame); frames at rest are full resolution and multisampled. Measured on the embedded
     * 3k head (docs/benchmarks/ui-edit.md): 36.0 / 34.4 frames per second of drag at ½ against 30.6 /
     * 26.2 at full resolution (it was full resolution below 20,000 triangles before).
     */
    static final double INTERACTIVE_SCALE = 0.5;
    /**
     * Interactive frames of meshes above {@link SceneRenderer#LOD_MIN_TRIANGLES} draw a coarser surface
     * over the same vertices ({@code render.InteractiveLod}); frames at rest always the full mesh.
     * Property {@code facefit.interactiveLod=false} switches it off.
     */
    private boolean interactiveLod = !"false".equals(System.getProperty("facefit.interactiveLod"));
    /** Samples of the offscreen rest framebuffer (0: draw straight into the canvas). */
    private final int restSamples;
    private org.facefit.render.RenderTarget restTarget, interactiveTarget;
    /** Changes whenever {@link #interactiveTarget} is made anew (the renderer keeps a surface per target). */
    private long interactiveSerial;
    private boolean interactive;
    private double interactiveScale = Double.NaN;

    /** The main view: a canvas without multisampling, frames at rest drawn {@link #SAMPLES}× multisampled offscreen. */
    public GLView() {
        this(0, Integer.getInteger("facefit.viewSamples", SAMPLES));
    }

    /** A view asking for {@code samples} (0 = none) multisamples; if the screen has none, it retries without. */
    GLView(int samples) {
        this(samples, 0);
    }

    private GLView(int samples, int restSamples) {
        super(glData(samples));
        this.restSamples = restSamples;
        setPreferredSize(new Dimension(640, 640));
        setMinimumSize(new Dimension(100, 100));
        CameraMouse mouse = new CameraMouse(this);
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    static GLData glData(int samples) {
        GLData d = new GLData();
        d.majorVersion = 3;
        d.minorVersion = 3;
        d.profile = GLData.Profile.CORE;
        d.forwardCompatible = true;
        d.doubleBuffer = true;
        d.depthSize = 24;
        d.samples = samples;
        d.sampleBuffers = samples > 0 ? 1 : 0;
        return d;
    }

    @Override
    public void initGL() {
        GL.createCapabilities();
        glRenderer = glGetString(GL_RENDERER) + " (OpenGL " + glGetString(GL_VERSION) + ")";
        FaceFitApp.timing("GL context created");
        if (rendererDisposed) {
            // Re-added to a window after removeNotify: a new context needs a new renderer.
            renderer = new SceneRenderer();
            renderer.setMesh(mesh);
            renderer.setTexture(texture);
            renderer.setBackground(backgroundTop, backgroundBottom);
            rendererDisposed = false;
        }
        renderer.init();
        FaceFitApp.timing("renderer initialised");
        renderer.setMode(mode.renderMode());
        renderer.setWireframeOverlay(edgeOverlay);
        if (effective.samples > 0) glEnable(GL_MULTISAMPLE);
        String info = glRenderer;
        java.awt.EventQueue.invokeLater(() -> glInfoListener.accept(info));
    }

    @Override
    public void paintGL() {
        long t0 = System.nanoTime();
        if (passTimes != null) passTimes.begin();
        drawFrame(interactive);
        if (passTimes != null) passTimes.mark("(blit, state)");
        swapBuffers();
        if (passTimes != null) passTimes.mark("swap");
        lastFrameNanos = System.nanoTime() - t0;
        paints.incrementAndGet();
        if (mesh != null && firstPaint.getCount() > 0) {
            firstPaint.countDown();
            firstPaintListener.run();
        }
    }

    @Override
    public void paint(Graphics g) {
        if (failed) return;
        try {
            long t0 = System.nanoTime();
            render();
            lastPaintNanos = System.nanoTime() - t0;
        } catch (RuntimeException e) {
            if (!multisampleFallbackTried && data.samples > 0 && context == 0) {
                // No multisampled visual: try once more without.
                multisampleFallbackTried = true;
                data.samples = 0;
                data.sampleBuffers = 0;
                repaint();
            } else {
                failed = true;
                if (Boolean.getBoolean("facefit.debugPaint")) e.printStackTrace();
                String msg = (context == 0 ? "OpenGL 3.3 is not available: " : "Drawing failed: ") + rootMessage(e);
                errorListener.accept(msg);
            }
        }
    }

    /**
     * Draws one frame into the canvas's back buffer: at rest {@link #restSamples}× multisampled offscreen
     * and resolved (or straight into the canvas), while interacting without multisampling, possibly at
     * reduced resolution and magnified.
     */
    private void drawFrame(boolean fast) {
        int w = framebufferWidth(), h = framebufferHeight();
        renderer.setInteractiveLod(fast && interactiveLod);
        if (fast) {
            double s = interactiveScale();
            int sw = Math.max(1, (int) Math.round(w * s)), sh = Math.max(1, (int) Math.round(h * s));
            // The surface offscreen (possibly at reduced resolution), copied or magnified into the canvas;
            // the overlays sharp on top at full resolution. The offscreen surface is kept: a frame in which
            // only the overlays changed (the curve following the mouse between drag steps) does not redraw it.
            org.facefit.render.RenderTarget before = interactiveTarget;
            interactiveTarget = sized(interactiveTarget, sw, sh, 0);
            if (interactiveTarget != before) interactiveSerial++;
            interactiveTarget.bind();
            if (!renderer.renderSurface(camera, sw, sh, interactiveSerial)) return;
            interactiveTarget.blitTo(0, w, h);
            if (passTimes != null) passTimes.mark(sw == w && sh == h ? "copy blit" : "magnify blit");
            // The canvas's depth format need not match the target's (no depth blit): depth-tested overlays
            // show through the surface until the interaction ends; the editor's are drawn on top anyway.
            glClearDepth(1.0);
            glClear(GL_DEPTH_BUFFER_BIT);
            renderer.renderOverlays(camera, w, h);
        } else if (restSamples > 0) {
            restTarget = sized(restTarget, w, h, restSamples);
            restTarget.bind();
            renderer.render(camera, w, h);
            restTarget.blitTo(0, w, h);
            if (passTimes != null) passTimes.mark("MSAA resolve");
        } else {
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            renderer.render(camera, w, h);
        }
    }

    private static org.facefit.render.RenderTarget sized(org.facefit.render.RenderTarget t, int w, int h, int samples) {
        if (t != null && t.width() == w && t.height() == h) return t;
        if (t != null) t.dispose();
        return new org.facefit.render.RenderTarget(w, h, samples);
    }

    /** Fraction of the resolution drawn while interacting (property {@code facefit.interactiveScale} overrides). */
    double interactiveScale() {
        if (!Double.isNaN(interactiveScale)) return interactiveScale;
        String p = System.getProperty("facefit.interactiveScale");
        if (p != null) return Math.max(0.1, Math.min(1, Double.parseDouble(p)));
        return INTERACTIVE_SCALE;
    }

    /**
     * Marks the start or end of an interaction (a drag): frames are drawn fast (no multisampling,
     * reduced resolution on large meshes) until it ends; the end redraws at full quality.
     */
    public void setInteractive(boolean on) {
        if (interactive == on) return;
        interactive = on;
        if (!on) repaint();
    }

    public boolean isInteractive() { return interactive; }

    /** Whether interactive frames of dense meshes draw the coarse surface (measurements switch it). */
    public void setInteractiveLod(boolean on) { interactiveLod = on; }

    /** Overrides the interactive resolution fraction (0.1..1; NaN: by mesh size), for measurements. */
    public void setInteractiveScale(double s) { interactiveScale = Double.isNaN(s) ? s : Math.max(0.1, Math.min(1, s)); }

    /** Live mesh frames from the thread that owns the mesh during a drag, or null to read the mesh again (see {@link SceneRenderer#setLiveFrames}). */
    public void setLiveFrames(org.facefit.render.CornerFrames frames) {
        renderer.setLiveFrames(frames);
    }

    /** Frees the renderer's GL objects while the context still exists; the canvas then drops it. */
    @Override
    public void removeNotify() {
        if (initCalled && context != 0 && !rendererDisposed) {
            try {
                runInContext(() -> {
                    renderer.dispose();
                    if (restTarget != null) restTarget.dispose();
                    if (interactiveTarget != null) interactiveTarget.dispose();
                    restTarget = interactiveTarget = null;
                });
            } catch (RuntimeException e) {
                // The context is going away anyway.
            }
            rendererDisposed = true;
        }
        super.removeNotify();
    }

    @Override
    public void update(Graphics g) {
        paint(g);
    }

    private static String rootMessage(Throwable e) {
        Throwable t = e;
        while (t.getCause() != null) t = t.getCause();
        return t.getMessage() != null ? t.getMessage() : t.toString();
    }

    /** Framebuffer pixels: component size times the screen's scale (HiDPI). */
    public int framebufferWidth() {
        return Math.max(1, (int) Math.round(getWidth() * scale()[0]));
    }

    public int framebufferHeight() {
        return Math.max(1, (int) Math.round(getHeight() * scale()[1]));
    }

    private double[] scale() {
        GraphicsConfiguration gc = getGraphicsConfiguration();
        if (gc == null) return new double[] {1, 1};
        AffineTransform t = gc.getDefaultTransform();
        return new double[] {t.getScaleX(), t.getScaleY()};
    }

    /** Shows a mesh and frames it from the front. */
    public void setMesh(Mesh m) {
        mesh = m;
        bounds = null;
        renderer.setMesh(m);
        fit();
    }

    public void setTexture(BufferedImage image) {
        texture = image;
        renderer.setTexture(image);
        repaint();
    }

    public Mesh mesh() { return mesh; }
    public BufferedImage texture() { return texture; }
    public ViewMode mode() { return mode; }
    public boolean edgeOverlay() { return edgeOverlay; }
    public Camera camera() { return camera; }
    public String glRenderer() { return glRenderer; }
    /** Multisamples of the context actually made (0 before the first paint or without MSAA). */
    int effectiveSamples() { return effective.samples; }
    /** Whether context creation failed with multisampling and was retried without. */
    boolean fellBackWithoutMultisampling() { return multisampleFallbackTried; }

    public void setMode(ViewMode m) {
        mode = m;
        renderer.setMode(m.renderMode());
        repaint();
    }

    public void setEdgeOverlay(boolean on) {
        edgeOverlay = on;
        renderer.setWireframeOverlay(on);
        repaint();
    }

    /** The background gradient, top and bottom (0xRRGGBB). */
    public void setBackgroundGradient(int top, int bottom) {
        backgroundTop = top;
        backgroundBottom = bottom;
        renderer.setBackground(top, bottom);
        repaint();
    }

    /** Frames the mesh from the front. */
    public void fit() {
        camera.preset(Camera.Preset.FRONT);
        refit();
    }

    /** Recentres on the mesh and frames it, keeping the direction of view. */
    public void refit() {
        if (mesh != null && mesh.vertexCount() > 0) {
            if (bounds == null) bounds = Bounds.of(mesh);
            camera.fit(bounds).zoom(FIT_TIGHTEN);
        }
        repaint();
    }

    /** Turns to a preset and frames the mesh. */
    public void preset(Camera.Preset p) {
        camera.preset(p);
        refit();
    }

    /** Runs a camera change and redraws. */
    public void moveCamera(Consumer<Camera> change) {
        change.accept(camera);
        repaint();
    }

    /** Marker discs and polylines drawn over the surface (the editor's feature points and template curves). */
    public void setOverlays(java.util.List<org.facefit.render.OverlayPoint> points, float diameterPixels, java.util.List<org.facefit.render.Polyline> lines) {
        renderer.setPoints(points, diameterPixels, true);
        renderer.setPolylines(lines);
        repaint();
    }

    /** Decides which mouse drags move the camera (an editor takes the left button in its modes). */
    public void setCameraFilter(java.util.function.Predicate<java.awt.event.MouseEvent> f) { cameraFilter = f; }
    boolean cameraAccepts(java.awt.event.MouseEvent e) { return cameraFilter.test(e); }
    /**
     * Draws now, on the calling (event) thread. A drag calls this after each step: AWT dispatches paint
     * events only when no other events wait, so under a stream of mouse drags {@link #repaint()} would starve.
     */
    public void renderNow() {
        if (isShowing()) paint(null);
    }

    private boolean frameRequested;

    /**
     * Draws soon, once, on the event thread: requests made before the frame is drawn collapse into it.
     * Unlike {@link #repaint()} (a low-priority paint event that a stream of mouse drags starves) the
     * frame is an ordinary event, so it takes turns with the mouse: the view shows the newest state at
     * the rate it can draw, however often mouse moves and finished drag steps ask.
     */
    public void requestFrame() {
        if (frameRequested) return;
        frameRequested = true;
        java.awt.EventQueue.invokeLater(this::requestedFrame);
    }

    /**
     * While interacting, a repaint request (overlays and panels changed with each mouse move) becomes a
     * {@link #requestFrame}, which collapses with the frame already asked for: as a separate paint event
     * it drew the same state a second time whenever the queue emptied.
     */
    @Override
    public void repaint(long tm, int x, int y, int width, int height) {
        if (interactive && java.awt.EventQueue.isDispatchThread()) requestFrame();
        else super.repaint(tm, x, y, width, height);
    }

    private void requestedFrame() {
        frameRequested = false;
        renderNow();
    }

    /**
     * Times every pass of the following frames into {@code t} (each pass then ends with a glFinish, so
     * frames get a little slower; for measurements), or null to stop. Event thread.
     */
    public void setPassTimes(org.facefit.render.PassTimes t) {
        passTimes = t;
        renderer.setPassTimes(t);
    }

    /** Duration of the last whole paint (canvas lock, make current, paintGL, unlock), nanoseconds. */
    public long lastPaintNanos() { return lastPaintNanos; }

    /** Duration of the last paintGL (render + swap), nanoseconds. */
    public long lastFrameNanos() { return lastFrameNanos; }

    /** How many frames have been drawn (for tests and timing). */
    public int paintCount() { return paints.get(); }

    /** Makes the next frame draw its surface even if nothing changed (measurements of the drawing itself). Event thread. */
    public void redrawSurface() { renderer.redrawSurface(); }

    /** Frames so far that drew the surface anew (the others kept it and drew only the overlays). Event thread. */
    public int surfaceDrawCount() { return renderer.surfaceDraws(); }
    /** Released after the first frame that showed a mesh. */
    public CountDownLatch firstPaint() { return firstPaint; }

    public void onGlInfo(Consumer<String> l) { glInfoListener = l; }
    public void onError(Consumer<String> l) { errorListener = l; }
    /**
     * Changes renderer state that needs no GL call (overlays, per-triangle scalars) and repaints; the
     * renderer uploads on the next frame. A renderer rebuilt after {@code removeNotify} starts without it.
     */
    public void updateRenderer(Consumer<SceneRenderer> change) {
        change.accept(renderer);
        repaint();
    }

    /** Runs (in the painting thread) after the first frame that showed a mesh. */
    public void onFirstPaint(Runnable r) { firstPaintListener = r; }

    /** Draws the current view into an image of the framebuffer's size (for Export → screenshot). */
    public BufferedImage snapshot() throws Exception {
        int w = framebufferWidth(), h = framebufferHeight();
        return executeInContext(() -> {
            drawFrame(false);
            ByteBuffer px = MemoryUtil.memAlloc(w * h * 4);
            try {
                glPixelStorei(GL_PACK_ALIGNMENT, 1);
                glReadBuffer(GL_BACK);
                glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
                BufferedImage img = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
                for (int y = 0; y < h; y++) {
                    for (int x = 0; x < w; x++) {
                        int i = 4 * ((h - 1 - y) * w + x);
                        img.setRGB(x, y, (px.get(i) & 255) << 16 | (px.get(i + 1) & 255) << 8 | (px.get(i + 2) & 255));
                    }
                }
                return img;
            } finally {
                MemoryUtil.memFree(px);
                repaint();
            }
        });
    }
}
