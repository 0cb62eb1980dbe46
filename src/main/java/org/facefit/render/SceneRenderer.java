package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.util.List;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.joml.Matrix4f;

/**
 * Draws a {@link Mesh} with OpenGL 3.3 core (VAOs, GLSL 330): shaded, textured or wireframe, with an
 * optional wireframe over the surface, a per-triangle colour overlay (heat-map), marker points,
 * polylines and a background gradient.
 *
 * <p>Calling order, all on the thread whose GL context is current:
 * 1. {@link #init()} 2. {@link #setMesh}, {@link #setTexture}, overlays, mode — any time
 * 3. {@link #render(Camera, int, int)} per frame, into whatever framebuffer is bound
 * (an {@code AWTGLCanvas}'s own, or an FBO from {@link RenderTarget}) 4. {@link #dispose()}.
 * The setters only record state; GL work happens in {@code render}, so they may also be called before
 * {@code init} (but still on the GL thread, or synchronised by the caller).
 *
 * <p>A frame is a sequence of passes over the same {@link ViewMatrices}: {@link BackgroundPass},
 * {@link SurfacePass} (the mesh's streams in {@link SurfaceGeometry}), {@link OverlayPass} (curves and
 * points) and {@link LabelPass}. Uploads go through {@link GlUploads}; a framebuffer that keeps its
 * pixels keeps its surface too ({@link KeptSurface}). While another thread changes the mesh (an
 * interactive drag) the geometry uploads frames handed over by {@link CornerFrames} instead.
 */
public final class SceneRenderer {

    /** How the surface is drawn. */
    public enum Mode {
        /** Lit grey-beige surface. */
        SHADED,
        /** Texture × light; falls back to {@link #SHADED} without a texture or UVs. */
        TEXTURED,
        /** Triangle edges only. */
        WIREFRAME
    }

    /** Default background, top and bottom of the gradient (0xRRGGBB). */
    public static final int DEFAULT_BACKGROUND_TOP = 0x5A6A80;
    public static final int DEFAULT_BACKGROUND_BOTTOM = 0x1C1F26;
    /** Untextured surface colour. */
    public static final int DEFAULT_SURFACE = 0xCFC4B8;
    public static final int DEFAULT_WIRE = 0x1E2A44;
    /** Meshes above this many triangles get an interactive level of detail ({@link #setInteractiveLod}). */
    public static final int LOD_MIN_TRIANGLES = IndexedSurface.LOD_MIN_TRIANGLES;
    /** About this many triangles in the interactive level of detail. */
    public static final int LOD_TRIANGLES = IndexedSurface.LOD_TRIANGLES;

    private final GlUploads uploads = new GlUploads();
    private final SurfaceStyle style = new SurfaceStyle();
    private final SurfaceGeometry geometry = new SurfaceGeometry(uploads);
    private final SurfaceTexture texture = new SurfaceTexture();
    private final BackgroundPass background = new BackgroundPass();
    private final SurfacePass surface = new SurfacePass();
    private final OverlayPass overlays = new OverlayPass();
    private final LabelPass labels = new LabelPass();
    private final KeptSurface kept = new KeptSurface();
    private final ViewMatrices matrices = new ViewMatrices();
    private boolean initialised;
    private boolean interactiveLod;
    private boolean clusterCulling = true;
    /** Per-pass timing while measuring ({@link #setPassTimes}), else null. */
    private PassTimes passTimes;

    /** Compiles the shaders and creates the buffers. Needs a current OpenGL 3.3 core context. */
    public void init() {
        if (initialised) return;
        surface.init();
        background.init();
        overlays.init();
        labels.init();
        geometry.init();
        texture.init();
        glBindVertexArray(0);
        initialised = true;
        GlUploads.checkError("init");
    }

    // ---------------------------------------------------------------- state

    /**
     * The mesh to draw, or {@code null} for none. The renderer keeps a reference and watches its version
     * counters; a different mesh also removes the per-triangle overlay (its values belong to the old
     * triangles).
     */
    public void setMesh(Mesh mesh) {
        geometry.setMesh(mesh);
    }

    public Mesh mesh() {
        return geometry.mesh();
    }

    /** The texture as {@code width × height} ARGB pixels, row 0 at the top; {@code null} removes it. The array is copied. */
    public void setTexture(int width, int height, int[] argb) {
        texture.set(width, height, argb);
    }

    /** The texture (row 0 at the top, as in {@link InterleavedU8}); {@code null} removes it. The pixels are copied. */
    public void setTexture(InterleavedU8 image) {
        if (image == null) setTexture(0, 0, null);
        else texture.own(image.width, image.height, Rgba.toArgb(image));
    }

    /** The texture from an AWT image; {@code null} removes it. */
    public void setTexture(BufferedImage image) {
        if (image == null) {
            setTexture(0, 0, null);
            return;
        }
        int w = image.getWidth(), h = image.getHeight();
        texture.own(w, h, image.getRGB(0, 0, w, h, null, 0, w));
    }

    public boolean hasTexture() {
        return texture.present();
    }

    public void setMode(Mode mode) {
        style.setMode(mode);
    }

    public Mode mode() {
        return style.mode;
    }

    /** Draws triangle edges over the shaded or textured surface. */
    public void setWireframeOverlay(boolean on) {
        style.wireframeOverlay = on;
    }

    public boolean wireframeOverlay() {
        return style.wireframeOverlay;
    }

    /** Wire colour (0xRRGGBB) and width in pixels (0.5..8). */
    public void setWireStyle(int rgb, float widthPixels) {
        style.setWire(rgb, widthPixels);
    }

    public void setSurfaceColor(int rgb) {
        style.surfaceColor = rgb;
    }

    /** The background gradient, top and bottom colours 0xRRGGBB. */
    public void setBackground(int topRgb, int bottomRgb) {
        background.set(topRgb, bottomRgb);
    }

    /**
     * Colours each triangle by {@code values[f]} mapped through {@code map} over {@code [min, max]};
     * NaN entries keep the surface colour. Pass {@code null} to remove. The array is copied; it must have
     * one entry per triangle of the current mesh.
     */
    public void setTriangleScalars(float[] values, float min, float max, ColorMap map) {
        Mesh mesh = geometry.mesh();
        if (values != null) {
            if (mesh == null || values.length != mesh.triangleCount()) {
                throw new IllegalArgumentException("per-triangle values: " + values.length
                        + ", triangles: " + (mesh == null ? 0 : mesh.triangleCount()));
            }
            if (!(max > min)) throw new IllegalArgumentException("scalar range needs max > min, got " + min + ".." + max);
        }
        geometry.setScalars(values == null ? null : values.clone(), min, max, map != null ? map : ColorMap.HEAT);
    }

    public void clearTriangleScalars() {
        setTriangleScalars(null, 0, 1, null);
    }

    /** Marker discs of {@code diameterPixels}; {@code onTop} draws them over the surface, else depth-tested with an offset. */
    public void setPoints(List<OverlayPoint> points, float diameterPixels, boolean onTop) {
        overlays.setPoints(points, diameterPixels, onTop);
    }

    public List<OverlayPoint> points() {
        return overlays.points();
    }

    public void setPolylines(List<Polyline> polylines) {
        overlays.setPolylines(polylines);
    }

    public List<Polyline> polylines() {
        return overlays.polylines();
    }

    /**
     * While on, meshes above {@link #LOD_MIN_TRIANGLES} triangles draw a coarser surface of about
     * {@link #LOD_TRIANGLES} triangles over the same vertices ({@link InteractiveLod}: the vertex buffers
     * and their uploads are shared, so it follows a drag). For interactive frames only — the caller
     * switches it off for every frame at rest. Plain (indexed) surface only; wireframe and heat-map draw
     * the full mesh.
     */
    public void setInteractiveLod(boolean on) {
        interactiveLod = on;
    }

    /**
     * Whether the indexed surface is drawn cluster by cluster, skipping those outside the view or facing
     * away where no opening shows them ({@link SurfaceClusters}); the picture is the same either way.
     * Always on but for {@code ClusterCullingGlTest}, whose reference draw submits every triangle.
     */
    void setClusterCulling(boolean on) {
        clusterCulling = on;
    }

    /**
     * While {@code frames} is set the renderer never reads the mesh's positions or UVs: each frame it
     * uploads the newest {@link CornerFrames.Frame} handed over by the thread that now owns the mesh (an
     * editor's drag worker), if any. {@code null} returns to watching the mesh's version counters (the
     * owner must have finished writing). The mesh's topology must not change meanwhile.
     */
    public void setLiveFrames(CornerFrames frames) {
        geometry.setLiveFrames(frames);
    }

    // ---------------------------------------------------------------- drawing

    /**
     * Draws one frame into the currently bound framebuffer, viewport {@code (0, 0, width, height)}:
     * clears colour and depth, then background, surface and overlays. Pass the framebuffer's size in
     * device pixels (on a HiDPI screen, the canvas size times the scale factor).
     */
    public void render(Camera camera, int width, int height) {
        if (!renderSurface(camera, width, height)) return;
        renderOverlays(camera, width, height);
    }

    /**
     * The first half of {@link #render}: uploads what changed, clears, draws background and surface.
     * With {@link #renderOverlays} a caller can draw the surface into a smaller framebuffer, magnify it
     * and put the overlays on top at full resolution (an interactive frame). Returns false for an empty viewport.
     */
    public boolean renderSurface(Camera camera, int width, int height) {
        return renderSurface(camera, width, height, 0);
    }

    /**
     * {@link #renderSurface(Camera, int, int)} into a framebuffer that keeps its pixels between frames
     * (an offscreen target the caller draws nothing else into), named by {@code target} (any number the
     * caller changes whenever that framebuffer is made anew; 0: none, always draw). When the last surface
     * drawn went into the same {@code target} from the same state — mesh data, texture, mode, colours,
     * level of detail, camera, size ({@link SurfaceKey}) — the framebuffer already holds this frame's
     * surface and nothing is drawn: a frame in which only the overlays changed (the curve following the
     * mouse between two drag steps) then costs the overlays and the blit alone.
     */
    public boolean renderSurface(Camera camera, int width, int height, long target) {
        if (!initialised) throw new IllegalStateException("SceneRenderer.init() was not called");
        if (width <= 0 || height <= 0) return false;
        geometry.syncMesh(style.wireframe());
        texture.sync(uploads);
        geometry.syncScalars();
        syncOverlays();
        mark("upload");
        matrices.set(camera, width, height);
        SurfaceKey key = new SurfaceKey(target, width, height, new Matrix4f(matrices.view), new Matrix4f(matrices.proj), geometry.mesh(),
                uploads.surfaceWrites(), style.mode, style.wireframeOverlay, style.wireColor, style.wireWidth, style.surfaceColor,
                background.top(), background.bottom(), interactiveLod, clusterCulling, geometry.hasScalars());
        if (kept.keep(key)) {
            mark("surface (kept)");
            return true;
        }

        glViewport(0, 0, width, height);
        glClearColor(0f, 0f, 0f, 1f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        mark("clear");

        background.draw();
        mark("background");
        if (geometry.hasTriangles()) surface.draw(matrices, style, geometry, texture, interactiveLod, clusterCulling);
        mark("surface");
        glBindVertexArray(0);
        glUseProgram(0);
        GlUploads.checkError("render surface");
        return true;
    }

    /** The second half of {@link #render}: lines, points and labels over what the framebuffer holds (viewport {@code width × height}). */
    public void renderOverlays(Camera camera, int width, int height) {
        if (!initialised) throw new IllegalStateException("SceneRenderer.init() was not called");
        if (width <= 0 || height <= 0) return;
        syncOverlays();
        matrices.set(camera, width, height);
        glViewport(0, 0, width, height);
        glDisable(GL_BLEND);
        mark("upload overlays");
        if (overlays.hasLines()) overlays.drawLines(matrices);
        mark("curves");
        if (overlays.hasPoints()) overlays.drawPoints(matrices);
        mark("points");
        if (labels.hasGlyphs()) labels.draw(matrices, overlays.pointsOnTop());
        mark("labels");
        glBindVertexArray(0);
        glUseProgram(0);
        GlUploads.checkError("render overlays");
    }

    private void syncOverlays() {
        if (overlays.syncPoints()) labels.sync(overlays.points(), overlays.pointDiameter());
        overlays.syncPolylines();
    }

    private void mark(String pass) {
        if (passTimes != null) passTimes.mark(pass);
    }

    // ---------------------------------------------------------------- measurements

    /** Makes the next {@link #renderSurface(Camera, int, int, long)} draw even if nothing changed (measurements). */
    public void redrawSurface() { kept.forget(); }

    /** Surfaces drawn so far (frames whose surface changed; tests and measurements). */
    public int surfaceDraws() { return kept.draws(); }

    /** Frames that kept the surface already in their framebuffer ({@link #renderSurface(Camera, int, int, long)}). */
    public int surfaceReuses() { return kept.reuses(); }

    /** Times the passes of each frame into {@code t} (measurements; each pass then ends with a glFinish), or null to stop. */
    public void setPassTimes(PassTimes t) {
        passTimes = t;
    }

    /** Triangles submitted by the last frame's surface draw (measurements). */
    public int drawnTriangles() {
        return geometry.drawnTriangles();
    }

    /** Mesh attribute uploads so far (tests and measurements). */
    public int uploadCount() {
        return uploads.meshUploads();
    }

    /** Frees every GL object. Needs the same current context as {@link #init()}. */
    public void dispose() {
        if (!initialised) return;
        surface.delete();
        background.delete();
        overlays.delete();
        labels.delete();
        geometry.delete();
        texture.delete();
        uploads.dispose();
        initialised = false;
    }
}
