package org.facefit.teach;

/**
 * One stage of a teaching lesson (the mapping stepper's {@link Stage}, the face-space lesson's and the pull
 * stepper's stages): a title, a short explanation and its equation as HTML fragments, shown as one page.
 */
public interface LessonStage {
    /** 0-based position in the lesson (the enum's ordinal). */
    int ordinal();

    String title();

    /** Short explanation (HTML fragment). */
    String explanation();

    /** The stage's equation (HTML fragment). */
    String equation();

    /** File-name stem of the stage's exported picture and table, e.g. {@code teach-4-weights}. */
    String fileStem();

    /** 1-based number shown to the user. */
    default int number() { return ordinal() + 1; }

    /** Whole HTML page for the explanation pane. */
    default String html() {
        return page(explanation(), equation());
    }

    /** The page of this stage (its number and title as the heading) with the given explanation and equation. */
    default String page(String explanation, String equation) {
        return "<html><body style='font-family:sans-serif'><h2>" + number() + ". " + title() + "</h2><p>" + explanation
                + "</p><p style='font-family:serif; font-size:115%'><i>" + equation + "</i></p></body></html>";
    }
}
