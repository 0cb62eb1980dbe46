package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import org.facefit.mesh.Mesh;

/**
 * The mesh as the surface pass draws it, and its uploads. The plain shaded or textured surface is drawn
 * through shared vertices ({@link IndexedSurface}); the wireframe and the per-triangle overlay need one
 * GL vertex per corner (barycentrics from {@code gl_VertexID}, flat per-triangle values) and use
 * {@link CornerArrays}. Both are {@link VertexStreams} read by the same shaders.
 *
 * <p>Each frame it compares {@link Mesh#positionsVersion()} and {@link Mesh#texCoordsVersion()} with
 * what it uploaded and re-uploads positions (with computed normals) or UVs only when they changed. While
 * another thread owns the mesh ({@link #setLiveFrames}) it uploads the frames that thread hands over.
 */
final class SurfaceGeometry {
    private static final int COLORMAP_SIZE = 256;

    private final GlUploads uploads;
    private VertexStreams corners;
    private IndexedSurface indexed;
    private int colorMapTexture;
    private Mesh mesh;
    private boolean meshChanged = true;
    private float[] scalars;
    private float scalarMin;
    private float scalarMax = 1;
    private ColorMap colorMap = ColorMap.HEAT;
    private boolean scalarsChanged = true;
    private int cornerCount;
    private float[] scalarScratch;
    private double[] vertexNormalScratch;
    private CornerFrames liveFrames;
    /** Whether the last sync chose the shared vertices (see {@link #indexedPath}). */
    private boolean drewIndexed;

    SurfaceGeometry(GlUploads uploads) {
        this.uploads = uploads;
    }

    /** Creates the GL objects; everything is uploaded again on the next sync. Needs a current context. */
    void init() {
        corners = VertexStreams.corners();
        indexed = new IndexedSurface();
        glBindVertexArray(0);
        colorMapTexture = glGenTextures();
        meshChanged = true;
        scalarsChanged = true;
    }

    Mesh mesh() { return mesh; }

    /** See {@link SceneRenderer#setMesh}: a different mesh also removes the per-triangle values. */
    void setMesh(Mesh m) {
        if (m != mesh) {
            mesh = m;
            meshChanged = true;
            scalars = null;
            scalarsChanged = true;
        }
    }

    /** Per-triangle values, checked by the caller, or {@code null}; the array is kept. */
    void setScalars(float[] values, float min, float max, ColorMap map) {
        scalars = values;
        scalarMin = min;
        scalarMax = max;
        colorMap = map;
        scalarsChanged = true;
    }

    boolean hasScalars() { return scalars != null; }

    float scalarMin() { return scalarMin; }

    float scalarMax() { return scalarMax; }

    int colorMapTexture() { return colorMapTexture; }

    void setLiveFrames(CornerFrames frames) { liveFrames = frames; }

    IndexedSurface indexed() { return indexed; }

    /** Triangles submitted by the last indexed draw. */
    int drawnTriangles() { return indexed == null ? 0 : indexed.drawnTriangles(); }

    /** Whether the last sync chose the shared vertices. */
    boolean drewIndexed() { return drewIndexed; }

    /** Whether there is anything to draw after the last sync. */
    boolean hasTriangles() {
        return mesh != null && (drewIndexed ? indexed.indexCount() : cornerCount) > 0;
    }

    /** Draws the per-corner streams with the bound program. */
    void drawCorners() {
        glBindVertexArray(corners.vao);
        glDrawArrays(GL_TRIANGLES, 0, cornerCount);
    }

    /**
     * Whether the surface is drawn through shared vertices: without wireframe and per-triangle values.
     */
    static boolean indexedPath(boolean wireframe, boolean scalars) {
        return !wireframe && !scalars;
    }

    /** Uploads what changed of the mesh for a frame drawn {@code wireframe} or not. */
    void syncMesh(boolean wireframe) {
        if (mesh == null) {
            cornerCount = 0;
            indexed.clearIndexCount();
            meshChanged = false;
            return;
        }
        if (meshChanged) {
            corners.forgetVersions();
            indexed.forgetVersions();
            scalarsChanged = true;
            meshChanged = false;
        }
        boolean ix = indexedPath(wireframe, scalars != null);
        drewIndexed = ix;
        if (liveFrames != null) {
            // Another thread owns the mesh now: draw only what it handed over.
            liveFrames.setIndexed(ix);
            CornerFrames.Frame f = liveFrames.take();
            if (f != null) {
                if (f.indexed == ix && ix) {
                    indexed.take(f, uploads);
                } else if (f.indexed == ix) {
                    corners.take(f, uploads);
                    cornerCount = f.vertexCount();
                }
                // A frame of the other kind (the mode changed mid-drag) is dropped; the next one follows.
                liveFrames.recycle(f);
            }
            return;
        }
        int coordinates = mesh.positions().length;
        if (vertexNormalScratch == null || vertexNormalScratch.length != coordinates) vertexNormalScratch = new double[coordinates];
        if (ix) {
            indexed.sync(mesh, uploads, vertexNormalScratch);
            return;
        }
        if (corners.syncPositions(mesh, VertexLayout.CORNERS, false, uploads, vertexNormalScratch) != null) {
            cornerCount = mesh.triangles().length;
        }
        corners.syncTexCoords(mesh, VertexLayout.CORNERS, false, uploads);
    }

    /** Uploads the per-triangle values and their colour map, if they changed. */
    void syncScalars() {
        if (!scalarsChanged) return;
        uploads.wroteSurface();
        int f = mesh == null ? 0 : mesh.triangleCount();
        scalarScratch = CornerArrays.triangleScalars(scalars, f, scalarScratch);
        GlUploads.replace(corners.extra, scalarScratch);
        GlUploads.colorMap(colorMapTexture, colorMap, COLORMAP_SIZE);
        scalarsChanged = false;
    }

    void delete() {
        corners.delete();
        indexed.delete();
        glDeleteTextures(colorMapTexture);
        corners = null;
        indexed = null;
    }
}
