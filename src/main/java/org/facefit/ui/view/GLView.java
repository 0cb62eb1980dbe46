package org.facefit.ui.view;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.GraphicsConfiguration;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;
import java.awt.EventQueue;
import java.awt.event.MouseEvent;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Predicate;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.render.Camera;
import org.facefit.render.CornerFrames;
import org.facefit.render.OverlayPoint;
import org.facefit.render.Polyline;
import org.facefit.render.SceneRenderer;
import org.facefit.settings.Settings;
import org.facefit.texture.OpeningCaps;
import org.lwjgl.opengl.GL;
import org.lwjgl.opengl.awt.AWTGLCanvas;

/**
 * The 3D view: an OpenGL 3.3 core canvas drawn on demand. Nothing draws in a loop; every change
 * (mesh, texture, mode, camera) calls {@link #repaint()}, and AWT's paint calls {@link #render()}.
 * The framebuffer is sized from the component size times the screen's scale factors, so HiDPI screens
 * get full-resolution pixels. Drawing is the shared {@link SceneRenderer}; the camera is a
 * {@link Camera}. All methods are for the event thread.
 *
 * <p>Frames at rest are multisampled; interactive frames ({@link FrameScheduler}) draw the surface at
 * reduced resolution into a kept offscreen target, with the coarser surface of dense meshes
 * ({@link SceneRenderer#setInteractiveLod}), and the overlays sharp on top ({@link ViewFrames}). Tests and
 * measuring tools read frame counts and timings from {@link #diagnostics()}.
 */
public final class GLView extends AWTGLCanvas {
    /** The light theme's background gradient, top and bottom (0xRRGGBB), until a theme sets one. */
    public static final int LIGHT_BACKGROUND_TOP = 0x8A94A3, LIGHT_BACKGROUND_BOTTOM = 0x4C5461;
    /** The fitted bounding sphere is loose around a head; come this much closer after a fit. */
    static final double FIT_TIGHTEN = 0.8;
    /** Multisampling of a frame at rest: the view's own offscreen framebuffer, resolved into the canvas. */
    static final int SAMPLES = 4;

    private final Camera camera = new Camera();
    private final FrameScheduler scheduler = new FrameScheduler(this::renderNow, this::repaint);
    private final ViewDiagnostics diagnostics = new ViewDiagnostics(() -> this.renderer);
    private final ViewFrames frames;
    private SceneRenderer renderer = new SceneRenderer();
    private boolean rendererDisposed;
    private int backgroundTop = LIGHT_BACKGROUND_TOP;
    private int backgroundBottom = LIGHT_BACKGROUND_BOTTOM;
    private Bounds bounds;
    private ViewMode mode = ViewMode.TEXTURED;
    private boolean edgeOverlay;
    private Mesh mesh;
    /** The head with its opening caps, drawn in place of {@link #mesh} once a mapping provides them, or null. */
    private volatile CappedHead caps;
    private volatile boolean live;
    private BufferedImage texture;
    private String glRenderer = "(not yet initialised)";
    private Consumer<String> glInfoListener = s -> { };
    private Consumer<String> errorListener = s -> { };
    private Runnable firstPaintListener = () -> { };
    private boolean multisampleFallbackTried;
    private boolean failed;
    private Predicate<MouseEvent> cameraFilter = e -> true;

    /** The main view: a canvas without multisampling, frames at rest drawn {@link #SAMPLES}× multisampled offscreen. */
    public GLView() {
        this(0, Settings.viewSamples(SAMPLES));
    }

    /** A view asking for {@code samples} (0 = none) multisamples; if the screen has none, it retries without. */
    GLView(int samples) {
        this(samples, 0);
    }

    private GLView(int samples, int restSamples) {
        super(ContextFormat.of(samples));
        this.frames = new ViewFrames(restSamples);
        setPreferredSize(new Dimension(640, 640));
        setMinimumSize(new Dimension(100, 100));
        CameraMouse mouse = new CameraMouse(this);
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
    }

    @Override
    public void initGL() {
        GL.createCapabilities();
        glRenderer = glGetString(GL_RENDERER) + " (OpenGL " + glGetString(GL_VERSION) + ")";
        StartupTiming.mark("GL context created");
        if (rendererDisposed) {
            // Re-added to a window after removeNotify: a new context needs a new renderer.
            renderer = new SceneRenderer();
            renderer.setMesh(caps != null ? caps.drawn() : mesh);
            renderer.setTexture(texture);
            renderer.setBackground(backgroundTop, backgroundBottom);
            rendererDisposed = false;
        }
        renderer.init();
        StartupTiming.mark("renderer initialised");
        renderer.setMode(mode.renderMode());
        renderer.setWireframeOverlay(edgeOverlay);
        if (effective.samples > 0) glEnable(GL_MULTISAMPLE);
        String info = glRenderer;
        EventQueue.invokeLater(() -> glInfoListener.accept(info));
    }

    @Override
    public void paintGL() {
        long t0 = System.nanoTime();
        diagnostics.beginFrame();
        drawFrame(scheduler.isInteractive());
        diagnostics.mark("(blit, state)");
        swapBuffers();
        diagnostics.mark("swap");
        if (diagnostics.painted(System.nanoTime() - t0, mesh != null)) firstPaintListener.run();
    }

    @Override
    public void paint(Graphics g) {
        if (failed) return;
        try {
            long t0 = System.nanoTime();
            render();
            diagnostics.paintTook(System.nanoTime() - t0);
        } catch (RuntimeException e) {
            if (!multisampleFallbackTried && data.samples > 0 && context == 0) {
                // No multisampled visual: try once more without.
                multisampleFallbackTried = true;
                data.samples = 0;
                data.sampleBuffers = 0;
                repaint();
            } else {
                failed = true;
                if (Settings.debugPaint()) e.printStackTrace();
                String msg = (context == 0 ? "OpenGL 3.3 is not available: " : "Drawing failed: ") + rootMessage(e);
                errorListener.accept(msg);
            }
        }
    }

    /** Draws one frame into the canvas's back buffer ({@link ViewFrames}), the caps following the head first. */
    private void drawFrame(boolean fast) {
        CappedHead c = caps;
        if (c != null && !live) c.sync();
        frames.draw(renderer, camera, framebufferWidth(), framebufferHeight(), fast, scheduler.interactiveScale(), diagnostics);
    }

    /** Frames at rest without multisampling while the application starts ({@code true}), or multisampled again (redraws). */
    public void setStartFrames(boolean on) {
        if (frames.setStartFrames(on)) repaint();
    }

    /** When frames are drawn: interactions, collapsing frame requests. */
    public FrameScheduler scheduler() { return scheduler; }

    /** Frame counts and timings, for tests and measurements. */
    public ViewDiagnostics diagnostics() { return diagnostics; }

    /**
     * Live mesh frames from the thread that owns the mesh during a drag, or null to read the mesh again
     * (see {@link SceneRenderer#setLiveFrames}).
     */
    public void setLiveFrames(CornerFrames frames) {
        live = frames != null;
        renderer.setLiveFrames(frames);
    }

    /** Frees the renderer's GL objects while the context still exists; the canvas then drops it. */
    @Override
    public void removeNotify() {
        if (initCalled && context != 0 && !rendererDisposed) {
            try {
                runInContext(() -> {
                    renderer.dispose();
                    frames.dispose();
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
        replaceMesh(m);
        fit();
    }

    /** Shows {@code m} in place of the shown mesh (the same head mapped anew: caps dropped), the camera where it is. */
    public void replaceMesh(Mesh m) {
        mesh = m;
        caps = null;
        bounds = null;
        renderer.setMesh(m);
        repaint();
    }

    /**
     * Draws the shown mesh with the caps of {@code plan} behind its openings ({@link OpeningCaps}),
     * following its positions and UVs; {@code null} draws the mesh alone. The plan must be for the shown mesh.
     */
    public void setCaps(OpeningCaps.Plan plan) {
        caps = plan == null || mesh == null ? null : new CappedHead(plan, mesh);
        renderer.setMesh(caps != null ? caps.drawn() : mesh);
        repaint();
    }

    /** The plan of the caps drawn behind the shown mesh's openings, or null. */
    public OpeningCaps.Plan capsPlan() {
        CappedHead c = caps;
        return c == null ? null : c.plan();
    }

    /** Whether the view draws caps behind the mesh's openings. */
    public boolean hasCaps() { return caps != null; }

    /**
     * The shown head as it is drawn, as a new mesh when it has caps (for an export), else the shown mesh itself.
     */
    public Mesh drawnMesh() {
        CappedHead c = caps;
        return c != null ? c.copy() : mesh;
    }

    /**
     * Hands the drawn head over to {@code frames} (the drag worker, which owns {@code head} now): with caps
     * they are placed from the head first. {@link #setLiveFrames} must be on.
     */
    public void captureLive(CornerFrames frames, Mesh head) {
        CappedHead c = caps;
        frames.capture(c != null && c.head() == head ? c.sync() : head);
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

    /** Orthographic (parallel) or perspective projection; the framing stays. */
    public void setOrthographic(boolean on) {
        camera.orthographic(on);
        repaint();
    }

    /** Runs a camera change and redraws. */
    public void moveCamera(Consumer<Camera> change) {
        change.accept(camera);
        repaint();
    }

    /** Marker discs and polylines drawn over the surface (the editor's feature points and template curves). */
    public void setOverlays(List<OverlayPoint> points, float diameterPixels, List<Polyline> lines) {
        renderer.setPoints(points, diameterPixels, true);
        renderer.setPolylines(lines);
        repaint();
    }

    /** Decides which mouse drags move the camera (an editor takes the left button in its modes). */
    public void setCameraFilter(Predicate<MouseEvent> f) { cameraFilter = f; }

    boolean cameraAccepts(MouseEvent e) { return cameraFilter.test(e); }

    /**
     * Draws now, on the calling (event) thread: AWT dispatches paint events only when no other events
     * wait, so under a stream of mouse drags {@link #repaint()} would starve ({@link FrameScheduler}).
     */
    private void renderNow() {
        if (isShowing()) paint(null);
    }

    /**
     * While interacting, a repaint request (overlays and panels changed with each mouse move) becomes a
     * {@link FrameScheduler#requestFrame}, which collapses with the frame already asked for. (The canvas's
     * constructor may repaint before the scheduler exists.)
     */
    @Override
    public void repaint(long tm, int x, int y, int width, int height) {
        if (scheduler != null && scheduler.collapsesRepaints()) scheduler.requestFrame();
        else super.repaint(tm, x, y, width, height);
    }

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
            try {
                drawFrame(false);
                return FrameReadback.backBuffer(w, h);
            } finally {
                repaint();
            }
        });
    }
}
