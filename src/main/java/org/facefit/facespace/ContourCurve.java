package org.facefit.facespace;

/**
 * The eight facial contour curves of the reference face (the paper's §2): vertex chains on the
 * reference mesh that the user pulls to craft a face (§3.1).
 */
public enum ContourCurve {
    /** The left eye opening (lid margins), closed. */
    LEFT_EYE(true),
    /** The right eye opening, closed. */
    RIGHT_EYE(true),
    /** The left eyebrow's centre line, medial to lateral. */
    LEFT_EYEBROW(false),
    /** The right eyebrow's centre line, medial to lateral. */
    RIGHT_EYEBROW(false),
    /** The nose's lower outline: right alar crease, round the right ala, subnasale, round the left ala. */
    NOSE(false),
    /** The upper lip's outer vermilion border, right corner to left corner through labiale superius. */
    UPPER_LIP(false),
    /** The lower lip's outer vermilion border, right corner to left corner through labiale inferius. */
    LOWER_LIP(false),
    /** The outline of the face: forehead, temples, cheeks, jaw, chin; closed. */
    FACE_BORDER(true);

    private final boolean closed;

    ContourCurve(boolean closed) {
        this.closed = closed;
    }

    /** Whether the chain is a loop (its last vertex joins its first). */
    public boolean closed() { return closed; }
}
