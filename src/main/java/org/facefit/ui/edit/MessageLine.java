package org.facefit.ui.edit;

import javax.swing.BorderFactory;
import javax.swing.JTextArea;

/**
 * The editor's message line under the side panel: three wrapped read-only rows saying what the
 * editor expects next or what went wrong, and a busy notice while the controller finishes the last
 * change in the background, after which the message from before comes back.
 */
final class MessageLine {
    /** Shown while the controller finishes the last change in the background. */
    static final String BUSY_MESSAGE = "Making the map fold-free… (a press stops it)";
    private final JTextArea area;
    private boolean shownBusy;
    private String beforeBusy;

    /** A line showing {@code text} first. */
    MessageLine(String text) {
        area = new JTextArea(text);
        area.setBorder(BorderFactory.createEmptyBorder(4, 6, 4, 6));
        area.setLineWrap(true);
        area.setWrapStyleWord(true);
        area.setEditable(false);
        area.setOpaque(false);
        area.setRows(3);
        area.setName("edit.message");
    }

    /** The component to lay out. */
    JTextArea component() { return area; }

    void setText(String text) { area.setText(text); }

    String getText() { return area.getText(); }

    /**
     * While the end of a drag untangles in the background (14 s on a 51k head) the view shows the
     * linear map with its folds: say so, and that a press need not wait; afterwards the message from
     * before comes back unless the controller reported something meanwhile.
     */
    void showBusy(boolean busy) {
        if (busy == shownBusy) return;
        shownBusy = busy;
        if (busy) {
            beforeBusy = area.getText();
            area.setText(BUSY_MESSAGE);
        } else if (BUSY_MESSAGE.equals(area.getText())) {
            area.setText(beforeBusy);
        }
    }
}
