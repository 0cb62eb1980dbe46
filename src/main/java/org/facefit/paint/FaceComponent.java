package org.facefit.paint;

/**
 * The ten face components of the facial texture analogies (crafting paper §4, Fig. 3), each painted by its own
 * image analogy. Left and right are the face's own (the character's left is the image's right in a frontal photo;
 * +x on the reference head).
 */
public enum FaceComponent {
    LEFT_EYE, RIGHT_EYE, LEFT_EYEBROW, RIGHT_EYEBROW, NOSE, MOUTH, FOREHEAD, LEFT_CHEEK, RIGHT_CHEEK, CHIN;

    /** Lower-case name with dashes, for file names and messages ({@code left-eye}). */
    public String fileName() {
        return name().toLowerCase(java.util.Locale.ROOT).replace('_', '-');
    }
}
