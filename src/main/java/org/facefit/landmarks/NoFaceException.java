package org.facefit.landmarks;

/** The photo holds no face the detector accepts; the message is {@value LandmarkResult#NO_FACE}. */
public final class NoFaceException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public NoFaceException() {
        super(LandmarkResult.NO_FACE);
    }
}
