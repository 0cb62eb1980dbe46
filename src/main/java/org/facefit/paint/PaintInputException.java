package org.facefit.paint;

/** Bad input to painting a face (photo, landmarks, face mesh, sizes): the message is one line naming the problem. */
public class PaintInputException extends IllegalArgumentException {
    public PaintInputException(String message) {
        super(message);
    }
}
