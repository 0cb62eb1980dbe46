package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.joml.Matrix4f;
import org.joml.Vector3f;
import org.lwjgl.system.MemoryUtil;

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
 * <p>The mesh is expanded to one GL vertex per triangle corner ({@link CornerArrays}). Each frame the
 * renderer compares {@link Mesh#positionsVersion()} and {@link Mesh#texCoordsVersion()} with what it
 * uploaded and re-uploads positions (and computed normals) or UVs only when they changed, into the
 * existing buffers ({@code glBufferSubData}) from arrays kept between frames. While another thread
 * changes the mesh (an interactive drag) it draws frames handed over by {@link CornerFrames} instead.
 *
 * <p>Lights are fixed to the camera: a key light from the upper right front and a weaker fill from the
 * left (Lambert), with a Blinn-Phong highlight from the key.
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
    /** Depth offset (NDC units) of depth-tested overlays towards the eye. */
    static final float OVERLAY_DEPTH_BIAS = 4e-4f;
    /** Labels sit beside their point, over surface that may be nearer (a nose): a larger offset. */
    static final float LABEL_DEPTH_BIAS = 1e-2f;
    private static final int COLORMAP_SIZE = 256;
    /** Label digits are 3×5 font pixels of this many screen pixels each. */
    static final int LABEL_SCALE = 2;
    /** The 3×5 digit glyphs, rows top to bottom, bit 14 = top left. */
    private static final int[] GLYPHS = {
        glyph("111", "101", "101", "101", "111"), glyph("010", "110", "010", "010", "111"),
        glyph("111", "001", "111", "100", "111"), glyph("111", "001", "111", "001", "111"),
        glyph("101", "101", "111", "001", "001"), glyph("111", "100", "111", "001", "111"),
        glyph("111", "100", "111", "101", "111"), glyph("111", "001", "001", "001", "001"),
        glyph("111", "101", "111", "101", "111"), glyph("111", "101", "111", "001", "111"),
    };

    private static int glyph(String... rows) {
        return Integer.parseInt(String.join("", rows), 2);
    }

    // Key light from the upper right front, fill from the left, in view space.
    private static final Vector3f KEY_DIR = new Vector3f(0.45f, 0.55f, 0.70f).normalize();
    private static final Vector3f FILL_DIR = new Vector3f(-0.75f, -0.05f, 0.45f).normalize();

    private Mode mode = Mode.SHADED;
    private boolean wireframeOverlay;
    private int backgroundTop = DEFAULT_BACKGROUND_TOP;
    private int backgroundBottom = DEFAULT_BACKGROUND_BOTTOM;
    private int surfaceColor = DEFAULT_SURFACE;
    private int wireColor = DEFAULT_WIRE;
    private float wireWidth = 1.0f;

    private Mesh mesh;
    private boolean meshChanged;
    private int texWidth;
    private int texHeight;
    private int[] texArgb;
    private boolean textureChanged;
    private float[] scalars;
    private float scalarMin;
    private float scalarMax = 1;
    private ColorMap colorMap = ColorMap.HEAT;
    private boolean scalarsChanged;
    private List<OverlayPoint> points = List.of();
    private float pointDiameter = 9f;
    private boolean pointsOnTop = true;
    private boolean pointsChanged;
    private List<Polyline> polylines = List.of();
    private boolean polylinesChanged;

    private boolean initialised;
    private ShaderProgram surfaceProgram;
    /** The surface without wireframe and per-triangle colours (the indexed path): no discard, so early depth tests. */
    private ShaderProgram plainSurfaceProgram;
    private ShaderProgram backgroundProgram;
    private ShaderProgram pointProgram;
    private ShaderProgram lineProgram;
    private ShaderProgram labelProgram;
    private int labelVao;
    private int labelVbo;
    private int labelGlyphCount;
    private int meshVao;
    private int positionVbo;
    private int normalVbo;
    private int uvVbo;
    private int scalarVbo;
    private int emptyVao;
    private int pointVao;
    private int pointVbo;
    private int lineVao;
    private int lineVbo;
    private int texture;
    private int colorMapTexture;
    private long uploadedPositionsVersion = -1;
    private long uploadedTexCoordsVersion = -1;
    private int cornerCount;
    private float[] positionScratch;
    private float[] normalScratch;
    private float[] uvScratch;
    private float[] scalarScratch;
    private double[] vertexNormalScratch;
    private CornerFrames liveFrames;
    private int indexedVao, ixPositionVbo, ixNormalVbo, ixUvVbo, ixElementVbo;
    private IndexedLayout layout, uploadedLayout;
    /** Clusters of the uploaded layout for culling ({@link SurfaceClusters}); its index order is the one uploaded. */
    private SurfaceClusters clusters;
    private boolean clusterCulling = !"false".equals(System.getProperty("facefit.clusterCulling"));
    private int[] rangeFirst = new int[0], rangeCount = new int[0];
    private int drawnTriangles;
    /** The interactive level of detail ({@link InteractiveLod}): its own element buffer over the indexed vertex buffers. */
    private int lodVao, lodElementVbo;
    private SurfaceClusters lodClusters;
    private IndexedLayout lodLayout;
    private boolean interactiveLod;
    private final org.joml.Vector3d eye = new org.joml.Vector3d();
    private long ixPositionsVersion = -1, ixTexCoordsVersion = -1;
    private int ixPositionFloats, ixNormalFloats, ixUvFloats, indexCount;
    private float[] ixPositionScratch, ixNormalScratch, ixUvScratch;
    /** Whether the last frame drew indexed (see {@link #indexedPath()}). */
    private boolean drewIndexed;
    private int positionFloats, normalFloats, uvFloats;
    private int uploads;
    /** Attribute and texture writes so far: part of {@link SurfaceKey}, so that any new data redraws the surface. */
    private long surfaceWrites;
    /** What the last surface draw was made from, and how many surface draws and reuses there were. */
    private SurfaceKey lastSurface;
    private int surfaceDraws, surfaceReuses;
    /** Direct staging buffer for attribute uploads, grown when needed and kept. */
    private FloatBuffer staging;
    private int pointCount;
    private final List<int[]> lineRanges = new ArrayList<>();
    private final Matrix4f view = new Matrix4f();
    private final Matrix4f proj = new Matrix4f();
    private final Matrix4f viewProj = new Matrix4f();
    /** Per-pass timing while measuring ({@link #setPassTimes}), else null. */
    private PassTimes passTimes;

    /** Compiles the shaders and creates the buffers. Needs a current OpenGL 3.3 core context. */
    public void init() {
        if (initialised) return;
        surfaceProgram = new ShaderProgram("surface", Shaders.SURFACE_VS, null, Shaders.SURFACE_FS);
        plainSurfaceProgram = new ShaderProgram("plain surface", Shaders.plain(Shaders.SURFACE_VS), null, Shaders.plain(Shaders.SURFACE_FS));
        backgroundProgram = new ShaderProgram("background", Shaders.BACKGROUND_VS, null, Shaders.BACKGROUND_FS);
        pointProgram = new ShaderProgram("points", Shaders.OVERLAY_VS, null, Shaders.POINT_FS);
        lineProgram = new ShaderProgram("lines", Shaders.OVERLAY_VS, Shaders.LINE_GS, Shaders.LINE_FS);
        labelProgram = new ShaderProgram("labels", Shaders.LABEL_VS, null, Shaders.LABEL_FS);

        meshVao = glGenVertexArrays();
        glBindVertexArray(meshVao);
        positionVbo = attribute(0, 3);
        normalVbo = attribute(1, 3);
        uvVbo = attribute(2, 2);
        scalarVbo = attribute(3, 2);

        // Indexed drawing of the plain surface (no wireframe, no per-triangle colours): shared vertices.
        indexedVao = glGenVertexArrays();
        glBindVertexArray(indexedVao);
        ixPositionVbo = attribute(0, 3);
        ixNormalVbo = attribute(1, 3);
        ixUvVbo = attribute(2, 2);
        ixElementVbo = glGenBuffers();
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ixElementVbo);
        lodVao = glGenVertexArrays();
        glBindVertexArray(lodVao);
        share(ixPositionVbo, 0, 3);
        share(ixNormalVbo, 1, 3);
        share(ixUvVbo, 2, 2);
        lodElementVbo = glGenBuffers();
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodElementVbo);

        emptyVao = glGenVertexArrays();

        pointVao = glGenVertexArrays();
        glBindVertexArray(pointVao);
        pointVbo = interleavedPositionColor();
        lineVao = glGenVertexArrays();
        glBindVertexArray(lineVao);
        lineVbo = interleavedPositionColor();
        labelVao = glGenVertexArrays();
        glBindVertexArray(labelVao);
        labelVbo = interleavedPositionColor();
        glBindVertexArray(0);

        texture = glGenTextures();
        colorMapTexture = glGenTextures();
        initialised = true;
        meshChanged = true;
        textureChanged = texArgb != null;
        scalarsChanged = true;
        pointsChanged = true;
        polylinesChanged = true;
        checkError("init");
    }

    private static int attribute(int location, int size) {
        int vbo = glGenBuffers();
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(location, size, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(location);
        return vbo;
    }

    /** Points attribute {@code location} of the bound VAO at an existing buffer. */
    private static void share(int vbo, int location, int size) {
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(location, size, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(location);
    }

    private static int interleavedPositionColor() {
        int vbo = glGenBuffers();
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(0, 3, GL_FLOAT, false, 24, 0L);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(1, 3, GL_FLOAT, false, 24, 12L);
        glEnableVertexAttribArray(1);
        return vbo;
    }

    // ---------------------------------------------------------------- state

    /**
     * The mesh to draw, or {@code null} for none. The renderer keeps a reference and watches its version
     * counters; a different mesh also removes the per-triangle overlay (its values belong to the old
     * triangles).
     */
    public void setMesh(Mesh mesh) {
        if (mesh != this.mesh) {
            this.mesh = mesh;
            meshChanged = true;
            scalars = null;
            scalarsChanged = true;
        }
    }

    public Mesh mesh() {
        return mesh;
    }

    /** The texture as {@code width × height} ARGB pixels, row 0 at the top; {@code null} removes it. The array is copied. */
    public void setTexture(int width, int height, int[] argb) {
        if (argb == null) {
            texArgb = null;
        } else {
            if (width <= 0 || height <= 0 || argb.length != width * height) {
                throw new IllegalArgumentException("texture " + width + "×" + height + " needs " + (long) width * height + " pixels, got " + argb.length);
            }
            texWidth = width;
            texHeight = height;
            texArgb = argb.clone();
        }
        textureChanged = true;
    }

    /** The texture (row 0 at the top, as in {@link InterleavedU8}); {@code null} removes it. The pixels are copied. */
    public void setTexture(InterleavedU8 image) {
        if (image == null) setTexture(0, 0, null);
        else setTexture(image.width, image.height, Rgba.toArgb(image));
    }

    /** The texture from an AWT image; {@code null} removes it. */
    public void setTexture(BufferedImage image) {
        if (image == null) {
            setTexture(0, 0, null);
            return;
        }
        int w = image.getWidth(), h = image.getHeight();
        setTexture(w, h, image.getRGB(0, 0, w, h, null, 0, w));
    }

    public boolean hasTexture() {
        return texArgb != null;
    }

    public void setMode(Mode mode) {
        this.mode = Objects.requireNonNull(mode, "mode");
    }

    public Mode mode() {
        return mode;
    }

    /** Draws triangle edges over the shaded or textured surface. */
    public void setWireframeOverlay(boolean on) {
        wireframeOverlay = on;
    }

    public boolean wireframeOverlay() {
        return wireframeOverlay;
    }

    /** Wire colour (0xRRGGBB) and width in pixels (0.5..8). */
    public void setWireStyle(int rgb, float widthPixels) {
        wireColor = rgb;
        wireWidth = Math.max(0.5f, Math.min(8f, widthPixels));
    }

    public void setSurfaceColor(int rgb) {
        surfaceColor = rgb;
    }

    /** The background gradient, top and bottom colours 0xRRGGBB. */
    public void setBackground(int topRgb, int bottomRgb) {
        backgroundTop = topRgb;
        backgroundBottom = bottomRgb;
    }

    /**
     * Colours each triangle by {@code values[f]} mapped through {@code map} over {@code [min, max]};
     * NaN entries keep the surface colour. Pass {@code null} to remove. The array is copied; it must have
     * one entry per triangle of the current mesh.
     */
    public void setTriangleScalars(float[] values, float min, float max, ColorMap map) {
        if (values != null) {
            if (mesh == null || values.length != mesh.triangleCount()) {
                throw new IllegalArgumentException("per-triangle values: " + values.length + ", triangles: " + (mesh == null ? 0 : mesh.triangleCount()));
            }
            if (!(max > min)) throw new IllegalArgumentException("scalar range needs max > min, got " + min + ".." + max);
        }
        scalars = values == null ? null : values.clone();
        scalarMin = min;
        scalarMax = max;
        colorMap = map != null ? map : ColorMap.HEAT;
        scalarsChanged = true;
    }

    public void clearTriangleScalars() {
        setTriangleScalars(null, 0, 1, null);
    }

    /** Marker discs of {@code diameterPixels}; {@code onTop} draws them over the surface, else depth-tested with an offset. */
    public void setPoints(List<OverlayPoint> points, float diameterPixels, boolean onTop) {
        this.points = points == null ? List.of() : List.copyOf(points);
        this.pointDiameter = Math.max(1f, diameterPixels);
        this.pointsOnTop = onTop;
        pointsChanged = true;
    }

    public List<OverlayPoint> points() {
        return points;
    }

    public void setPolylines(List<Polyline> polylines) {
        this.polylines = polylines == null ? List.of() : List.copyOf(polylines);
        polylinesChanged = true;
    }

    public List<Polyline> polylines() {
        return polylines;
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
        syncMesh();
        syncTexture();
        syncScalars();
        syncPoints();
        syncPolylines();
        mark("upload");
        matrices(camera, width, height);
        SurfaceKey key = new SurfaceKey(target, width, height, new Matrix4f(view), new Matrix4f(proj), mesh, surfaceWrites, mode, wireframeOverlay,
                wireColor, wireWidth, surfaceColor, backgroundTop, backgroundBottom, interactiveLod, clusterCulling, scalars != null);
        if (target != 0 && key.equals(lastSurface)) {
            surfaceReuses++;
            mark("surface (kept)");
            return true;
        }
        lastSurface = key;
        surfaceDraws++;

        glViewport(0, 0, width, height);
        glClearColor(0f, 0f, 0f, 1f);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        mark("clear");

        drawBackground();
        mark("background");
        if (mesh != null && (drewIndexed ? indexCount : cornerCount) > 0) drawSurface();
        mark("surface");
        glBindVertexArray(0);
        glUseProgram(0);
        checkError("render surface");
        return true;
    }

    /** The second half of {@link #render}: lines, points and labels over what the framebuffer holds (viewport {@code width × height}). */
    public void renderOverlays(Camera camera, int width, int height) {
        if (!initialised) throw new IllegalStateException("SceneRenderer.init() was not called");
        if (width <= 0 || height <= 0) return;
        syncPoints();
        syncPolylines();
        matrices(camera, width, height);
        glViewport(0, 0, width, height);
        glDisable(GL_BLEND);
        mark("upload overlays");
        if (!lineRanges.isEmpty()) drawLines(width, height);
        mark("curves");
        if (pointCount > 0) drawPoints();
        mark("points");
        if (labelGlyphCount > 0) drawLabels(width, height);
        mark("labels");
        glBindVertexArray(0);
        glUseProgram(0);
        checkError("render overlays");
    }

    /** Everything a surface draw depends on (see {@link #renderSurface(Camera, int, int, long)}); the mesh by identity. */
    private record SurfaceKey(long target, int width, int height, Matrix4f view, Matrix4f proj, Mesh mesh, long writes, Mode mode, boolean wire,
                              int wireColor, float wireWidth, int surfaceColor, int backgroundTop, int backgroundBottom, boolean lod, boolean culling,
                              boolean scalars) {
        @Override
        public boolean equals(Object o) {
            return o instanceof SurfaceKey k && target == k.target && width == k.width && height == k.height && view.equals(k.view) && proj.equals(k.proj)
                    && mesh == k.mesh && writes == k.writes && mode == k.mode && wire == k.wire && wireColor == k.wireColor && wireWidth == k.wireWidth
                    && surfaceColor == k.surfaceColor && backgroundTop == k.backgroundTop && backgroundBottom == k.backgroundBottom && lod == k.lod
                    && culling == k.culling && scalars == k.scalars;
        }

        @Override
        public int hashCode() {
            return java.util.Objects.hash(target, width, height, writes);
        }
    }

    /** Makes the next {@link #renderSurface(Camera, int, int, long)} draw even if nothing changed (measurements). */
    public void redrawSurface() { lastSurface = null; }

    /** Surfaces drawn so far (frames whose surface changed; tests and measurements). */
    public int surfaceDraws() { return surfaceDraws; }

    /** Frames that kept the surface already in their framebuffer ({@link #renderSurface(Camera, int, int, long)}). */
    public int surfaceReuses() { return surfaceReuses; }

    /** Times the passes of each frame into {@code t} (measurements; each pass then ends with a glFinish), or null to stop. */
    public void setPassTimes(PassTimes t) {
        passTimes = t;
    }

    private void mark(String pass) {
        if (passTimes != null) passTimes.mark(pass);
    }

    private void matrices(Camera camera, int width, int height) {
        camera.eye(eye);
        camera.viewMatrix(view);
        camera.projectionMatrix(width, height, proj);
        proj.mul(view, viewProj);
    }

    /**
     * The gradient, first, without depth. (Drawing it after the surface at the far plane, so that only
     * uncovered pixels are shaded, measured no faster on llvmpipe: the full-screen triangle's cost is
     * its rasterisation, not its shading.)
     */
    private void drawBackground() {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(false);
        backgroundProgram.use();
        backgroundProgram.setRgb("uTop", backgroundTop);
        backgroundProgram.setRgb("uBottom", backgroundBottom);
        glBindVertexArray(emptyVao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDepthMask(true);
    }

    private void drawSurface() {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        ShaderProgram p = drewIndexed ? plainSurfaceProgram : surfaceProgram;
        p.use();
        p.set("uView", view);
        p.set("uProj", proj);
        boolean textured = mode == Mode.TEXTURED && texArgb != null && mesh.hasTexCoords();
        p.set("uMode", mode == Mode.WIREFRAME ? 2 : (textured ? 1 : 0));
        p.set("uHasTexture", textured);
        p.set("uTexture", 0);
        p.set("uColorMap", 1);
        p.set("uWireOverlay", wireframeOverlay);
        p.setRgb("uWireColor", mode == Mode.WIREFRAME ? 0xD8E0F0 : wireColor);
        p.set("uWireWidth", wireWidth);
        p.set("uHasScalars", scalars != null);
        p.set("uScalarRange", scalarMin, scalarMax);
        p.setRgb("uBaseColor", surfaceColor);
        p.set("uKeyDir", KEY_DIR.x, KEY_DIR.y, KEY_DIR.z);
        p.set("uFillDir", FILL_DIR.x, FILL_DIR.y, FILL_DIR.z);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, colorMapTexture);
        glActiveTexture(GL_TEXTURE0);
        if (drewIndexed) {
            glBindVertexArray(indexedVao);
            drawIndexed();
        } else {
            glBindVertexArray(meshVao);
            glDrawArrays(GL_TRIANGLES, 0, cornerCount);
        }
    }

    /** The indexed surface: the clusters that can show ({@link SurfaceClusters#cull}), or all of it. */
    private void drawIndexed() {
        SurfaceClusters clusters = this.clusters;
        if (interactiveLod && clusters != null && indexCount / 3 > LOD_MIN_TRIANGLES) {
            clusters = lod();
            glBindVertexArray(lodVao);
        }
        if (!clusterCulling || clusters == null) {
            glDrawElements(GL_TRIANGLES, clusters == null ? indexCount : clusters.indices.length, GL_UNSIGNED_INT, 0L);
            drawnTriangles = clusters == null ? indexCount / 3 : clusters.indices.length / 3;
            return;
        }
        int n = clusters.clusterCount();
        if (rangeFirst.length < n) {
            rangeFirst = new int[n];
            rangeCount = new int[n];
        }
        int ranges = clusters.cull(viewProj, (float) eye.x, (float) eye.y, (float) eye.z, rangeFirst, rangeCount);
        drawnTriangles = clusters.visibleTriangles();
        if (ranges == 0) return;
        if (ranges == 1) {
            glDrawElements(GL_TRIANGLES, 3 * rangeCount[0], GL_UNSIGNED_INT, 12L * rangeFirst[0]);
            return;
        }
        try (org.lwjgl.system.MemoryStack stack = org.lwjgl.system.MemoryStack.stackPush()) {
            java.nio.IntBuffer counts = stack.mallocInt(ranges);
            org.lwjgl.PointerBuffer offsets = stack.mallocPointer(ranges);
            for (int k = 0; k < ranges; k++) {
                counts.put(k, 3 * rangeCount[k]);
                offsets.put(k, 12L * rangeFirst[k]);
            }
            glMultiDrawElements(GL_TRIANGLES, counts, GL_UNSIGNED_INT, offsets);
        }
    }

    /**
     * The coarse surface of the uploaded layout, built on first use from the positions drawn then (see
     * {@link InteractiveLod}) and uploaded into its own element buffer.
     */
    private SurfaceClusters lod() {
        if (lodClusters != null && lodLayout == uploadedLayout) return lodClusters;
        float[] p = clusters.positions();
        int[] coarse = InteractiveLod.decimate(uploadedLayout.indices, p, LOD_TRIANGLES, InteractiveLod.boundaryVertices(uploadedLayout));
        lodClusters = new SurfaceClusters(coarse, p, uploadedLayout.vertexOf);
        lodClusters.refresh(p);
        lodLayout = uploadedLayout;
        java.nio.IntBuffer ib = MemoryUtil.memAllocInt(Math.max(1, coarse.length));
        try {
            ib.put(lodClusters.indices).flip();
            glBindVertexArray(lodVao);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, lodElementVbo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, ib, GL_STATIC_DRAW);
        } finally {
            MemoryUtil.memFree(ib);
        }
        return lodClusters;
    }

    /** Meshes above this many triangles get an interactive level of detail ({@link #setInteractiveLod}). */
    public static final int LOD_MIN_TRIANGLES = 60_000;
    /** About this many triangles in the interactive level of detail. */
    public static final int LOD_TRIANGLES = 30_000;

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
     * On by default (property {@code facefit.clusterCulling=false} switches the default off, for measurements).
     */
    public void setClusterCulling(boolean on) {
        clusterCulling = on;
    }

    /** Triangles submitted by the last frame's surface draw (measurements). */
    public int drawnTriangles() {
        return drawnTriangles;
    }

    private void drawLines(int width, int height) {
        ShaderProgram p = lineProgram;
        p.use();
        p.set("uViewProj", viewProj);
        p.set("uPointSize", 1f);
        p.set("uViewport", width, height);
        glBindVertexArray(lineVao);
        for (int i = 0; i < lineRanges.size(); i++) {
            Polyline pl = polylines.get(i);
            int[] r = lineRanges.get(i);
            if (r[1] == 0) continue;
            depthForOverlay(pl.onTop(), p);
            p.set("uWidth", pl.widthPixels());
            glDrawArrays(GL_LINES, r[0], r[1]);
        }
        glEnable(GL_DEPTH_TEST);
    }

    private void drawPoints() {
        ShaderProgram p = pointProgram;
        p.use();
        p.set("uViewProj", viewProj);
        p.set("uPointSize", pointDiameter);
        depthForOverlay(pointsOnTop, p);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(pointVao);
        glDrawArrays(GL_POINTS, 0, pointCount);
        glDisable(GL_PROGRAM_POINT_SIZE);
        glEnable(GL_DEPTH_TEST);
    }

    private void drawLabels(int width, int height) {
        ShaderProgram p = labelProgram;
        p.use();
        p.set("uViewProj", viewProj);
        p.set("uViewport", width, height);
        p.set("uSpriteSize", 6f * LABEL_SCALE);
        for (int i = 0; i < GLYPHS.length; i++) p.set("uGlyphs[" + i + "]", GLYPHS[i]);
        p.setRgb("uTextColor", 0xFFFFFF);
        p.setRgb("uBoxColor", 0x202020);
        depthForOverlay(pointsOnTop, p);
        if (!pointsOnTop) p.set("uDepthBias", LABEL_DEPTH_BIAS);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(labelVao);
        glDrawArrays(GL_POINTS, 0, labelGlyphCount);
        glDisable(GL_PROGRAM_POINT_SIZE);
        glEnable(GL_DEPTH_TEST);
    }

    private static void depthForOverlay(boolean onTop, ShaderProgram p) {
        if (onTop) {
            glDisable(GL_DEPTH_TEST);
            p.set("uDepthBias", 0f);
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LEQUAL);
            p.set("uDepthBias", OVERLAY_DEPTH_BIAS);
        }
    }

    // ---------------------------------------------------------------- uploads

    /**
     * The plain shaded or textured surface is drawn indexed ({@link IndexedLayout}); the wireframe and
     * the per-triangle overlay need one GL vertex per corner (barycentrics from {@code gl_VertexID},
     * flat per-triangle values) and keep {@link CornerArrays}.
     */
    boolean indexedPath() {
        return !wireframeOverlay && mode != Mode.WIREFRAME && scalars == null;
    }

    private void syncMesh() {
        if (mesh == null) {
            cornerCount = 0;
            indexCount = 0;
            meshChanged = false;
            return;
        }
        if (meshChanged) {
            uploadedPositionsVersion = uploadedTexCoordsVersion = -1;
            ixPositionsVersion = ixTexCoordsVersion = -1;
            scalarsChanged = true;
            meshChanged = false;
        }
        boolean ix = indexedPath();
        drewIndexed = ix;
        if (liveFrames != null) {
            // Another thread owns the mesh now: draw only what it handed over.
            liveFrames.setIndexed(ix);
            CornerFrames.Frame f = liveFrames.take();
            if (f != null) {
                if (f.indexed == ix && ix) {
                    uploadLayout(f.layout, f.positions);
                    clusters.refresh(f.positions);
                    if (lodClusters != null) lodClusters.refresh(f.positions);
                    ixPositionFloats = uploadInPlace(ixPositionVbo, f.positions, ixPositionFloats);
                    ixNormalFloats = uploadInPlace(ixNormalVbo, f.normals, ixNormalFloats);
                    ixUvFloats = uploadInPlace(ixUvVbo, f.texCoords, ixUvFloats);
                    ixPositionsVersion = f.positionsVersion;
                    ixTexCoordsVersion = f.texCoordsVersion;
                    uploads++;
                } else if (f.indexed == ix) {
                    positionFloats = uploadInPlace(positionVbo, f.positions, positionFloats);
                    normalFloats = uploadInPlace(normalVbo, f.normals, normalFloats);
                    uvFloats = uploadInPlace(uvVbo, f.texCoords, uvFloats);
                    uploadedPositionsVersion = f.positionsVersion;
                    uploadedTexCoordsVersion = f.texCoordsVersion;
                    cornerCount = f.vertexCount();
                    uploads++;
                }
                // A frame of the other kind (the mode changed mid-drag) is dropped; the next one follows.
                liveFrames.recycle(f);
            }
            return;
        }
        if (vertexNormalScratch == null || vertexNormalScratch.length != mesh.positions().length) vertexNormalScratch = new double[mesh.positions().length];
        if (ix) {
            try {
                IndexedLayout l = IndexedLayout.of(mesh, layout);
                boolean relayout = l != uploadedLayout;
                layout = l;
                if (relayout || mesh.positionsVersion() != ixPositionsVersion) {
                    ixPositionScratch = l.positions(mesh, ixPositionScratch);
                    uploadLayout(l, ixPositionScratch);
                    clusters.refresh(ixPositionScratch);
                    if (lodClusters != null) lodClusters.refresh(ixPositionScratch);
                    if (relayout && indexCount / 3 > LOD_MIN_TRIANGLES) {
                        lod(); // built with the mesh, not in the first interactive frame
                        glBindVertexArray(0);
                    }
                    ixNormalScratch = l.normals(mesh, ixNormalScratch, vertexNormalScratch);
                    ixPositionFloats = uploadInPlace(ixPositionVbo, ixPositionScratch, ixPositionFloats);
                    ixNormalFloats = uploadInPlace(ixNormalVbo, ixNormalScratch, ixNormalFloats);
                    ixPositionsVersion = mesh.positionsVersion();
                    uploads++;
                }
                if (relayout || mesh.texCoordsVersion() != ixTexCoordsVersion) {
                    ixUvScratch = l.texCoords(mesh, ixUvScratch);
                    ixUvFloats = uploadInPlace(ixUvVbo, ixUvScratch, ixUvFloats);
                    ixTexCoordsVersion = mesh.texCoordsVersion();
                }
            } catch (ArrayIndexOutOfBoundsException e) {
                // The mesh changed while this frame read it (a mapping session being built on the shown
                // mesh in the background writes its UVs and positions): lay out and upload again next frame.
                layout = null;
                ixPositionsVersion = ixTexCoordsVersion = -1;
            }
            return;
        }
        if (mesh.positionsVersion() != uploadedPositionsVersion) {
            positionScratch = CornerArrays.positions(mesh, positionScratch);
            normalScratch = CornerArrays.normals(mesh, normalScratch, vertexNormalScratch);
            positionFloats = uploadInPlace(positionVbo, positionScratch, positionFloats);
            normalFloats = uploadInPlace(normalVbo, normalScratch, normalFloats);
            uploadedPositionsVersion = mesh.positionsVersion();
            cornerCount = mesh.triangles().length;
            uploads++;
        }
        if (mesh.texCoordsVersion() != uploadedTexCoordsVersion) {
            uvScratch = CornerArrays.texCoords(mesh, uvScratch);
            uvFloats = uploadInPlace(uvVbo, uvScratch, uvFloats);
            uploadedTexCoordsVersion = mesh.texCoordsVersion();
        }
    }

    /**
     * Sends the index buffer of a layout that is not the one uploaded, in the order of its clusters
     * ({@link SurfaceClusters}, binned by the GL vertex {@code positions} of the layout).
     */
    private void uploadLayout(IndexedLayout l, float[] positions) {
        // A drag's frames come with the drag worker's own layout object, equal to the one uploaded: keep
        // the clusters and the level of detail (rebuilding them cost the first drag frame ≈ 0.3 s at 51k).
        if (l == uploadedLayout || l.sameAs(uploadedLayout)) return;
        surfaceWrites++;
        clusters = new SurfaceClusters(l.indices, positions, l.vertexOf);
        lodClusters = null;
        lodLayout = null;
        java.nio.IntBuffer ib = MemoryUtil.memAllocInt(Math.max(1, l.indices.length));
        try {
            ib.put(clusters.indices).flip();
            glBindVertexArray(indexedVao);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ixElementVbo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, ib, GL_STATIC_DRAW);
            glBindVertexArray(0);
        } finally {
            MemoryUtil.memFree(ib);
        }
        uploadedLayout = l;
        indexCount = l.indices.length;
    }

    /**
     * While {@code frames} is set the renderer never reads the mesh's positions or UVs: each frame it
     * uploads the newest {@link CornerFrames.Frame} handed over by the thread that now owns the mesh (an
     * editor's drag worker), if any. {@code null} returns to watching the mesh's version counters (the
     * owner must have finished writing). The mesh's topology must not change meanwhile.
     */
    public void setLiveFrames(CornerFrames frames) {
        liveFrames = frames;
    }

    /** Mesh attribute uploads so far (tests and measurements). */
    public int uploadCount() {
        return uploads;
    }

    private void syncScalars() {
        if (!scalarsChanged) return;
        surfaceWrites++;
        int f = mesh == null ? 0 : mesh.triangleCount();
        scalarScratch = CornerArrays.triangleScalars(scalars, f, scalarScratch);
        upload(scalarVbo, scalarScratch);
        ByteBuffer lut = MemoryUtil.memAlloc(COLORMAP_SIZE * 4);
        try {
            for (int i = 0; i < COLORMAP_SIZE; i++) {
                int rgb = colorMap.rgb(i / (double) (COLORMAP_SIZE - 1));
                lut.put((byte) (rgb >> 16)).put((byte) (rgb >> 8)).put((byte) rgb).put((byte) 255);
            }
            lut.flip();
            glBindTexture(GL_TEXTURE_2D, colorMapTexture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, COLORMAP_SIZE, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, lut);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        } finally {
            MemoryUtil.memFree(lut);
        }
        scalarsChanged = false;
    }

    private void syncTexture() {
        if (!textureChanged) return;
        textureChanged = false;
        surfaceWrites++;
        if (texArgb == null) return;
        ByteBuffer buf = MemoryUtil.memAlloc(texWidth * texHeight * 4);
        try {
            // Rows go up in the order given (row 0 = top of the image = texture t 0); the shader flips v.
            for (int argb : texArgb) {
                buf.put((byte) (argb >> 16)).put((byte) (argb >> 8)).put((byte) argb).put((byte) 255);
            }
            buf.flip();
            glBindTexture(GL_TEXTURE_2D, texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, texWidth, texHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, buf);
            glGenerateMipmap(GL_TEXTURE_2D);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        } finally {
            MemoryUtil.memFree(buf);
        }
    }

    private void syncPoints() {
        if (!pointsChanged) return;
        float[] data = new float[points.size() * 6];
        int i = 0;
        for (OverlayPoint pt : points) {
            i = putVertex(data, i, pt.x(), pt.y(), pt.z(), pt.rgb());
        }
        upload(pointVbo, data);
        pointCount = points.size();
        // Labels: one sprite per digit, to the upper right of the disc (offsets in pixels, y up).
        List<float[]> glyphs = new ArrayList<>();
        float s = LABEL_SCALE;
        for (OverlayPoint pt : points) {
            if (pt.label() < 0) continue;
            String digits = Integer.toString(pt.label());
            float x0 = pointDiameter / 2 + 1 + 3 * s;   // sprite centre = cell area left edge + 3 cells
            float y0 = pointDiameter / 2 + 1;
            for (int k = 0; k < digits.length(); k++) {
                glyphs.add(new float[] {(float) pt.x(), (float) pt.y(), (float) pt.z(), digits.charAt(k) - '0', x0 + 4 * s * k, y0});
            }
        }
        float[] ld = new float[glyphs.size() * 6];
        for (int g = 0; g < glyphs.size(); g++) System.arraycopy(glyphs.get(g), 0, ld, 6 * g, 6);
        upload(labelVbo, ld);
        labelGlyphCount = glyphs.size();
        pointsChanged = false;
    }

    private void syncPolylines() {
        if (!polylinesChanged) return;
        lineRanges.clear();
        int total = 0;
        for (Polyline pl : polylines) total += segments(pl);
        float[] data = new float[total * 2 * 6];
        int i = 0;
        int first = 0;
        for (Polyline pl : polylines) {
            int n = pl.pointCount();
            int segs = segments(pl);
            double[] p = pl.xyz();
            for (int s = 0; s < segs; s++) {
                int a = s, b = (s + 1) % n;
                i = putVertex(data, i, p[3 * a], p[3 * a + 1], p[3 * a + 2], pl.rgb());
                i = putVertex(data, i, p[3 * b], p[3 * b + 1], p[3 * b + 2], pl.rgb());
            }
            lineRanges.add(new int[] {first, 2 * segs});
            first += 2 * segs;
        }
        upload(lineVbo, data);
        polylinesChanged = false;
    }

    private static int segments(Polyline pl) {
        int n = pl.pointCount();
        if (n < 2) return 0;
        return pl.closed() && n > 2 ? n : n - 1;
    }

    private static int putVertex(float[] d, int i, double x, double y, double z, int rgb) {
        d[i++] = (float) x;
        d[i++] = (float) y;
        d[i++] = (float) z;
        d[i++] = ((rgb >> 16) & 255) / 255f;
        d[i++] = ((rgb >> 8) & 255) / 255f;
        d[i++] = (rgb & 255) / 255f;
        return i;
    }

    private static void upload(int vbo, float[] data) {
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        FloatBuffer fb = MemoryUtil.memAllocFloat(Math.max(1, data.length));
        try {
            fb.put(data).flip();
            glBufferData(GL_ARRAY_BUFFER, fb, GL_DYNAMIC_DRAW);
        } finally {
            MemoryUtil.memFree(fb);
        }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    /**
     * Uploads {@code data} into {@code vbo}: {@code glBufferSubData} into the existing storage when
     * it already holds {@code allocatedFloats == data.length} floats, else new storage. The staging
     * buffer is kept between calls, so an unchanged mesh size allocates nothing.
     *
     * @return the floats the buffer now holds
     */
    private int uploadInPlace(int vbo, float[] data, int allocatedFloats) {
        surfaceWrites++;
        int n = Math.max(1, data.length);
        if (staging == null || staging.capacity() < n) {
            if (staging != null) MemoryUtil.memFree(staging);
            staging = MemoryUtil.memAllocFloat(n);
        }
        staging.clear();
        staging.put(data).flip();
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        if (allocatedFloats == data.length && data.length > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, staging);
        else glBufferData(GL_ARRAY_BUFFER, staging, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        return data.length;
    }

    static void checkError(String where) {
        int e = glGetError();
        if (e != GL_NO_ERROR) throw new IllegalStateException("OpenGL error 0x" + Integer.toHexString(e) + " in " + where);
    }

    /** Frees every GL object. Needs the same current context as {@link #init()}. */
    public void dispose() {
        if (!initialised) return;
        surfaceProgram.delete();
        plainSurfaceProgram.delete();
        backgroundProgram.delete();
        pointProgram.delete();
        lineProgram.delete();
        labelProgram.delete();
        glDeleteBuffers(new int[] {positionVbo, normalVbo, uvVbo, scalarVbo, pointVbo, lineVbo, labelVbo, ixPositionVbo, ixNormalVbo, ixUvVbo, ixElementVbo});
        glDeleteVertexArrays(new int[] {meshVao, emptyVao, pointVao, lineVao, labelVao, indexedVao, lodVao});
        glDeleteBuffers(lodElementVbo);
        lodClusters = null;
        lodLayout = null;
        glDeleteTextures(new int[] {texture, colorMapTexture});
        initialised = false;
        if (staging != null) MemoryUtil.memFree(staging);
        staging = null;
        positionFloats = normalFloats = uvFloats = 0;
        ixPositionFloats = ixNormalFloats = ixUvFloats = 0;
        uploadedLayout = null;
        clusters = null;
        indexCount = 0;
        ixPositionsVersion = ixTexCoordsVersion = -1;
        uploadedPositionsVersion = -1;
        uploadedTexCoordsVersion = -1;
    }
}
