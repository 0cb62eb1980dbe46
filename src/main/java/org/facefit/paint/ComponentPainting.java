package org.facefit.paint;

/**
 * One component's analogy in a {@link FacePainting}.
 *
 * @param component  which component
 * @param result     its B′ over the whole texture (transparent outside its target) and {@link AnalogyResult#source}
 *                   as indices y·width + x into the painting's photo
 * @param sourcePixels the photo pixels it could copy (its widened photo mask)
 * @param targetPixels the texels it synthesised (its widened texture mask)
 * @param millis     wall time of its analogy
 * @param cpuMillis  CPU time of the thread that ran it (the machine may be shared)
 */
public record ComponentPainting(FaceComponent component, AnalogyResult result, int sourcePixels, int targetPixels,
                                long millis, long cpuMillis) {
}
