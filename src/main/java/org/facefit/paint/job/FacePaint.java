package org.facefit.paint.job;

import org.facefit.paint.AnalogyMonitor;

/**
 * What the command, the app and the teaching stages ask of a painting: the face's texture painted from the example
 * photo by facial texture analogies (crafting paper §4, Fig. 3), with every intermediate image kept for teaching.
 * {@link FacePaints#standard()} says which implementation is in use.
 */
public interface FacePaint {
    /**
     * Paints {@code face}'s texture from {@code example}. Progress and cancellation through {@code monitor}
     * (an {@link org.facefit.paint.AnalogyCancelledException} after cancel); bad input is a {@link PaintInputException}
     * or an {@link org.facefit.paint.AnalogyInputException}.
     */
    PaintedFace paint(PaintExample example, PaintFace face, PaintSettings settings, AnalogyMonitor monitor);

    /** One line naming the method, for the summary and the status bar. */
    String describe();
}
