package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import org.lwjgl.system.MemoryUtil;

/**
 * Sends data to GL objects for {@link SceneRenderer}: vertex attributes, element buffers and textures.
 * It keeps one direct staging buffer for attribute uploads (grown when needed, so an unchanged mesh size
 * allocates nothing) and counts the writes that change what the surface looks like, which are part of
 * {@link SurfaceKey}. Needs a current context; one drawing thread.
 */
final class GlUploads {
    private FloatBuffer staging;
    /** Attribute and texture writes of the surface so far: any new data draws the surface anew. */
    private long surfaceWrites;
    /** Mesh attribute uploads so far (tests and measurements). */
    private int meshUploads;

    long surfaceWrites() { return surfaceWrites; }

    /** Counts a write of surface data made elsewhere (a new index order). */
    void wroteSurface() { surfaceWrites++; }

    int meshUploads() { return meshUploads; }

    /** Counts one upload of mesh attributes (positions with normals, or a live frame). */
    void uploadedMesh() { meshUploads++; }

    /** A new buffer behind attribute {@code location} of the bound VAO, {@code size} floats per vertex. */
    static int attribute(int location, int size) {
        int vbo = glGenBuffers();
        share(vbo, location, size);
        return vbo;
    }

    /** Points attribute {@code location} of the bound VAO at an existing buffer. */
    static void share(int vbo, int location, int size) {
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(location, size, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(location);
    }

    /** A new buffer of interleaved position (location 0) and colour (location 1) for the bound VAO. */
    static int interleavedPositionColor() {
        int vbo = glGenBuffers();
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glVertexAttribPointer(0, 3, GL_FLOAT, false, 24, 0L);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(1, 3, GL_FLOAT, false, 24, 12L);
        glEnableVertexAttribArray(1);
        return vbo;
    }

    /** Replaces the storage of {@code vbo} by {@code data} (small, changing overlay data). */
    static void replace(int vbo, float[] data) {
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

    /** Sends {@code indices} into the element buffer {@code ebo} of {@code vao} (leaves {@code vao} bound). */
    static void elements(int vao, int ebo, int[] indices) {
        IntBuffer ib = MemoryUtil.memAllocInt(Math.max(1, indices.length));
        try {
            ib.put(indices).flip();
            glBindVertexArray(vao);
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, ib, GL_STATIC_DRAW);
        } finally {
            MemoryUtil.memFree(ib);
        }
    }

    /**
     * Uploads {@code data} into {@code vbo}: {@code glBufferSubData} into the existing storage when
     * it already holds {@code allocatedFloats == data.length} floats, else new storage. Counts as a
     * surface write.
     *
     * @return the floats the buffer now holds
     */
    int inPlace(int vbo, float[] data, int allocatedFloats) {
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

    /**
     * {@code argb} (w × h) resampled to nw × nh by the nearest pixel: a texture beyond the GPU's
     * largest side is shown at that side; texture coordinates are relative, so the mapping is unchanged.
     */
    static int[] resample(int[] argb, int w, int h, int nw, int nh) {
        int[] out = new int[nw * nh];
        for (int y = 0; y < nh; y++) {
            int sy = (int) Math.min(h - 1, ((long) y * h + h / 2) / nh);
            for (int x = 0; x < nw; x++) out[y * nw + x] = argb[sy * w + (int) Math.min(w - 1, ((long) x * w + w / 2) / nw)];
        }
        return out;
    }

    /**
     * The image texture from {@code width × height} ARGB pixels, row 0 at the top, mipmapped ({@link Mipmaps},
     * made here rather than by {@code glGenerateMipmap}). Rows go up in the order given (row 0 = top of the
     * image = texture t 0); the shader flips v. The pixels go up as they are (BGRA bytes of little-endian
     * ARGB ints) into an RGB texture: alpha reads as 1.
     */
    static void image(int texture, int width, int height, int[] argb) {
        int max = glGetInteger(GL_MAX_TEXTURE_SIZE);
        if (max > 0 && (width > max || height > max)) {
            double s = (double) max / Math.max(width, height);
            int w = Math.max(1, Math.min(max, (int) Math.round(width * s))), h = Math.max(1, Math.min(max, (int) Math.round(height * s)));
            argb = resample(argb, width, height, w, h);
            width = w;
            height = h;
        }
        IntBuffer buf = MemoryUtil.memAllocInt(width * height);
        try {
            glBindTexture(GL_TEXTURE_2D, texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
            int level = 0;
            int[] px = argb;
            for (int w = width, h = height; ; level++) {
                buf.clear();
                buf.put(px, 0, w * h).flip();
                glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, w, h, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, buf);
                if (w == 1 && h == 1) break;
                px = Mipmaps.halve(px, w, h);
                w = Mipmaps.half(w);
                h = Mipmaps.half(h);
            }
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, level);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        } finally {
            MemoryUtil.memFree(buf);
        }
    }

    /** A {@code size × 1} lookup texture of {@code map} over [0, 1], nearest filtering. */
    static void colorMap(int texture, ColorMap map, int size) {
        ByteBuffer lut = MemoryUtil.memAlloc(size * 4);
        try {
            for (int i = 0; i < size; i++) {
                int rgb = map.rgb(i / (double) (size - 1));
                lut.put((byte) (rgb >> 16)).put((byte) (rgb >> 8)).put((byte) rgb).put((byte) 255);
            }
            lut.flip();
            glBindTexture(GL_TEXTURE_2D, texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, lut);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        } finally {
            MemoryUtil.memFree(lut);
        }
    }

    static void checkError(String where) {
        int e = glGetError();
        if (e != GL_NO_ERROR) throw new IllegalStateException("OpenGL error 0x" + Integer.toHexString(e) + " in " + where);
    }

    /** Frees the staging buffer. */
    void dispose() {
        if (staging != null) MemoryUtil.memFree(staging);
        staging = null;
    }
}
