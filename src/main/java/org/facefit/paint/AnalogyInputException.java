package org.facefit.paint;

/** Bad input to an image analogy: the message is one line naming the image and the problem. */
public final class AnalogyInputException extends IllegalArgumentException {
    private static final long serialVersionUID = 1L;

    public AnalogyInputException(String message) {
        super(message);
    }
}
