package org.facefit.paint.job;

/** The painting in use: the one place that chooses the {@link FacePaint} implementation. */
public final class FacePaints {
    private FacePaints() {
    }

    /** Elliptical components from the landmarks and front-view portraits ({@link EllipseComponents}). */
    public static FacePaint standard() {
        return new EllipseComponents();
    }
}
