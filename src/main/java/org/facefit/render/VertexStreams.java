package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import org.facefit.mesh.Mesh;

/**
 * One vertex array of the surface: positions (location 0), normals (1) and UVs (2) in their own
 * buffers, with the mesh versions they were filled at and the floats each buffer holds (so an upload of
 * the same size writes into the existing storage). The surface keeps two of these over the same
 * shaders ({@link SurfaceGeometry}), filled the same way from a {@link VertexLayout}: one GL vertex per
 * triangle corner, with per-triangle values at location 3, and shared vertices drawn through an element
 * buffer.
 */
final class VertexStreams {
    final int vao;
    final int positions;
    final int normals;
    final int texCoords;
    /** The fourth buffer: per-triangle values (location 3) per corner, or the element buffer when indexed. */
    final int extra;
    long positionsVersion = -1;
    long texCoordsVersion = -1;
    private int positionFloats;
    private int normalFloats;
    private int uvFloats;
    private float[] positionScratch;
    private float[] normalScratch;
    private float[] uvScratch;

    private VertexStreams(boolean indexed) {
        vao = glGenVertexArrays();
        glBindVertexArray(vao);
        positions = GlUploads.attribute(0, 3);
        normals = GlUploads.attribute(1, 3);
        texCoords = GlUploads.attribute(2, 2);
        if (indexed) {
            extra = glGenBuffers();
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, extra);
        } else {
            extra = GlUploads.attribute(3, 2);
        }
    }

    /** Per-corner streams with per-triangle values at location 3. */
    static VertexStreams corners() {
        return new VertexStreams(false);
    }

    /** Shared-vertex streams drawn through an element buffer. */
    static VertexStreams indexed() {
        return new VertexStreams(true);
    }

    /** Makes the next upload read the mesh again. */
    void forgetVersions() {
        positionsVersion = texCoordsVersion = -1;
    }

    /**
     * Uploads positions and normals of {@code mesh} through {@code layout} when its positions changed
     * since the last upload, or {@code always}; returns the positions uploaded, or null.
     */
    float[] syncPositions(Mesh mesh, VertexLayout layout, boolean always, GlUploads up, double[] vertexNormalScratch) {
        if (!always && mesh.positionsVersion() == positionsVersion) return null;
        positionScratch = layout.positions(mesh, positionScratch);
        normalScratch = layout.normals(mesh, normalScratch, vertexNormalScratch);
        uploadPositions(up, positionScratch, normalScratch);
        positionsVersion = mesh.positionsVersion();
        up.uploadedMesh();
        return positionScratch;
    }

    /** Uploads the UVs of {@code mesh} through {@code layout} when they changed since the last upload, or {@code always}. */
    void syncTexCoords(Mesh mesh, VertexLayout layout, boolean always, GlUploads up) {
        if (!always && mesh.texCoordsVersion() == texCoordsVersion) return;
        uvScratch = layout.texCoords(mesh, uvScratch);
        uvFloats = up.inPlace(texCoords, uvScratch, uvFloats);
        texCoordsVersion = mesh.texCoordsVersion();
    }

    /** Uploads a frame handed over by the thread that owns the mesh (laid out as these streams are). */
    void take(CornerFrames.Frame f, GlUploads up) {
        uploadPositions(up, f.positions, f.normals);
        uvFloats = up.inPlace(texCoords, f.texCoords, uvFloats);
        positionsVersion = f.positionsVersion;
        texCoordsVersion = f.texCoordsVersion;
        up.uploadedMesh();
    }

    private void uploadPositions(GlUploads up, float[] p, float[] n) {
        positionFloats = up.inPlace(positions, p, positionFloats);
        normalFloats = up.inPlace(normals, n, normalFloats);
    }

    void delete() {
        glDeleteBuffers(new int[] {positions, normals, texCoords, extra});
        glDeleteVertexArrays(vao);
        positionFloats = normalFloats = uvFloats = 0;
        forgetVersions();
    }
}
