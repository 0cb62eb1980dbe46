package org.facefit.ui.view;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import org.lwjgl.system.MemoryUtil;

/** The back buffer of the current context read into an image (Export → screenshot of the 3D view). */
final class FrameReadback {
    private FrameReadback() {
    }

    /** The {@code w × h} back buffer as an RGB image, top row first (OpenGL's rows go up). */
    static BufferedImage backBuffer(int w, int h) {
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
        }
    }
}
