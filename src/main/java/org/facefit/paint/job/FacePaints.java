package org.facefit.paint.job;

/** The painting in use: the one place that chooses the {@link FacePaint} implementation. */
public final class FacePaints {
    private FacePaints() {
    }

    /**
     * The paper's painting (001 §4): ten components from the landmarks and the texture layout, structural portraits
     * ({@link org.facefit.paint.FacePainter}).
     */
    public static FacePaint standard() {
        return new FacePainterPaint();
    }

    /** The simpler painting kept for comparison: elliptical components and front-view portraits ({@link EllipseComponents}). */
    public static FacePaint ellipses() {
        return new EllipseComponents();
    }
}
