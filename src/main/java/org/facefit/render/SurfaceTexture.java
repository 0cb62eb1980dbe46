package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

/**
 * The image on the textured surface: its pixels as given (copied, {@code width × height} ARGB, row 0 at
 * the top) and the GL texture they go to on the next frame after a change. Part of {@link SceneRenderer}.
 */
final class SurfaceTexture {
    private int width;
    private int height;
    private int[] argb;
    private boolean changed;
    private int texture;

    /** {@code null} removes the image; the array is copied. */
    void set(int width, int height, int[] argb) {
        own(width, height, argb == null ? null : argb.clone());
    }

    /** As {@link #set}, keeping {@code argb} itself: for an array no one else holds (a texture of 2^26 pixels is 256 MB). */
    void own(int width, int height, int[] argb) {
        if (argb == null) {
            this.argb = null;
        } else {
            if (width <= 0 || height <= 0 || argb.length != width * height) {
                throw new IllegalArgumentException("texture " + width + "×" + height + " needs " + (long) width * height
                        + " pixels, got " + argb.length);
            }
            this.width = width;
            this.height = height;
            this.argb = argb;
        }
        changed = true;
    }

    boolean present() { return argb != null; }

    int texture() { return texture; }

    /** Creates the GL texture; the image goes up on the next sync. */
    void init() {
        texture = glGenTextures();
        changed = argb != null;
    }

    /** Uploads the image if it changed. */
    void sync(GlUploads uploads) {
        if (!changed) return;
        changed = false;
        uploads.wroteSurface();
        if (argb == null) return;
        GlUploads.image(texture, width, height, argb);
    }

    void delete() {
        glDeleteTextures(texture);
    }
}
