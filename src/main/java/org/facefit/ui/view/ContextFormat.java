package org.facefit.ui.view;

import org.lwjgl.opengl.awt.GLData;

/**
 * The OpenGL context {@link GLView} asks for: version 3.3, core profile, forward compatible,
 * double-buffered, a 24-bit depth buffer and optional multisampling.
 */
final class ContextFormat {
    private ContextFormat() { }

    /** A context request with {@code samples} multisamples (0 = none). */
    static GLData of(int samples) {
        GLData d = new GLData();
        d.majorVersion = 3;
        d.minorVersion = 3;
        d.profile = GLData.Profile.CORE;
        d.forwardCompatible = true;
        d.doubleBuffer = true;
        d.depthSize = 24;
        d.samples = samples;
        d.sampleBuffers = samples > 0 ? 1 : 0;
        return d;
    }
}
