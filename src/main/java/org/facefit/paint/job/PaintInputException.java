package org.facefit.paint.job;

/** Bad input to a painting job (a photo without a face, a face of another topology): one line naming the file. */
public final class PaintInputException extends RuntimeException {
    public PaintInputException(String message) {
        super(message);
    }
}
