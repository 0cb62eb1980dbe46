package org.facefit.render;

/** No OpenGL 3.3 core context could be had; the message is one line saying what was tried. */
public class GlUnavailableException extends RuntimeException {
    public GlUnavailableException(String message) {
        super(message);
    }

    public GlUnavailableException(String message, Throwable cause) {
        super(message, cause);
    }
}
