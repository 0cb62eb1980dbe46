package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.lwjgl.system.MemoryUtil;

/**
 * An offscreen framebuffer (RGBA8 colour + 24-bit depth renderbuffers), optionally multisampled and
 * resolved into a single-sample FBO for reading back. Needs a current context.
 *
 * <p>Calling order: 1. {@code new RenderTarget(w, h, samples)} 2. {@link #bind()} 3. draw
 * 4. {@link #readArgb()} or {@link #readImage()} 5. {@link #dispose()}.
 */
public final class RenderTarget {
    private final int width;
    private final int height;
    private final int samples;
    private final int fbo;
    private final int color;
    private final int depth;
    private final int resolveFbo;
    private final int resolveColor;

    /** @param samples 0 or 1 for none, else the MSAA sample count (clamped to what the driver allows) */
    public RenderTarget(int width, int height, int samples) {
        if (width <= 0 || height <= 0 || width > 16384 || height > 16384) throw new IllegalArgumentException(
                "render size must be 1..16384 a side, got " + width + "×" + height);
        this.width = width;
        this.height = height;
        int max = glGetInteger(GL_MAX_SAMPLES);
        this.samples = samples <= 1 ? 0 : Math.min(samples, max);
        fbo = glGenFramebuffers();
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        color = glGenRenderbuffers();
        glBindRenderbuffer(GL_RENDERBUFFER, color);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, this.samples, GL_RGBA8, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
        depth = glGenRenderbuffers();
        glBindRenderbuffer(GL_RENDERBUFFER, depth);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, this.samples, GL_DEPTH_COMPONENT24, width, height);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
        checkComplete("render");
        if (this.samples > 0) {
            resolveFbo = glGenFramebuffers();
            glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
            resolveColor = glGenRenderbuffers();
            glBindRenderbuffer(GL_RENDERBUFFER, resolveColor);
            glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor);
            checkComplete("resolve");
        } else {
            resolveFbo = 0;
            resolveColor = 0;
        }
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    private static void checkComplete(String which) {
        int status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) throw new IllegalStateException(which + " framebuffer incomplete: 0x"
                + Integer.toHexString(status));
    }

    public int width() { return width; }
    public int height() { return height; }
    public int samples() { return samples; }

    /** Makes this the draw and read framebuffer. */
    public void bind() {
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    }

    /** Pixels as ARGB (alpha 255), row 0 at the top (glReadPixels' rows are flipped). Leaves this target bound. */
    public int[] readArgb() {
        int src = fbo;
        if (samples > 0) {
            glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
            glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            src = resolveFbo;
        }
        glBindFramebuffer(GL_FRAMEBUFFER, src);
        ByteBuffer buf = MemoryUtil.memAlloc(width * height * 4);
        try {
            glPixelStorei(GL_PACK_ALIGNMENT, 1);
            glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, buf);
            GlUploads.checkError("glReadPixels");
            int[] out = new int[width * height];
            for (int y = 0; y < height; y++) {
                int row = (height - 1 - y) * width;
                int in = y * width * 4;
                for (int x = 0; x < width; x++, in += 4) {
                    int r = buf.get(in) & 255, g = buf.get(in + 1) & 255, b = buf.get(in + 2) & 255;
                    out[row + x] = 0xFF000000 | (r << 16) | (g << 8) | b;
                }
            }
            return out;
        } finally {
            MemoryUtil.memFree(buf);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        }
    }

    /** {@link #readArgb()} as a {@code TYPE_INT_RGB} image. */
    public BufferedImage readImage() {
        BufferedImage img = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        img.setRGB(0, 0, width, height, readArgb(), 0, width);
        return img;
    }

    /** {@link #readArgb()} as the core's image type. */
    public InterleavedU8 readRgbImage() {
        return Rgba.fromArgb(width, height, readArgb());
    }

    /**
     * Copies the colour of this target into framebuffer {@code drawFbo} (0 = the window's), scaled to
     * {@code dstWidth × dstHeight} at its lower left: resolves a multisampled target (sizes must then
     * match) and magnifies a single-sample one with linear filtering. Leaves {@code drawFbo} bound.
     */
    public void blitTo(int drawFbo, int dstWidth, int dstHeight) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo);
        boolean same = dstWidth == width && dstHeight == height;
        glBlitFramebuffer(0, 0, width, height, 0, 0, dstWidth, dstHeight, GL_COLOR_BUFFER_BIT, same ? GL_NEAREST : GL_LINEAR);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo);
    }

    public void dispose() {
        glDeleteFramebuffers(fbo);
        glDeleteRenderbuffers(color);
        glDeleteRenderbuffers(depth);
        if (resolveFbo != 0) {
            glDeleteFramebuffers(resolveFbo);
            glDeleteRenderbuffers(resolveColor);
        }
    }
}
