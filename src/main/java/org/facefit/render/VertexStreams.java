package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

/**
 * One vertex array of the surface: positions (location 0), normals (1) and UVs (2) in their own
 * buffers, with the mesh versions they were filled at and the floats each buffer holds (so an upload of
 * the same size writes into the existing storage). The surface keeps two of these over the same
 * shaders ({@link SurfaceGeometry}): one GL vertex per triangle corner, with per-triangle values at
 * location 3, and shared vertices drawn through an element buffer.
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

    void uploadPositions(GlUploads up, float[] p, float[] n) {
        positionFloats = up.inPlace(positions, p, positionFloats);
        normalFloats = up.inPlace(normals, n, normalFloats);
    }

    void uploadTexCoords(GlUploads up, float[] uv) {
        uvFloats = up.inPlace(texCoords, uv, uvFloats);
    }

    void delete() {
        glDeleteBuffers(new int[] {positions, normals, texCoords, extra});
        glDeleteVertexArrays(vao);
        positionFloats = normalFloats = uvFloats = 0;
        forgetVersions();
    }
}
