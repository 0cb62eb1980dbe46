package org.facefit.ui.stepper;

import java.awt.Color;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.ListCellRenderer;
import org.facefit.teach.LessonStage;

/** The steppers' list of stages: "N. title", the selected one on a light blue ground. */
public final class StageCell {
    private StageCell() {
    }

    /** A renderer for a list of stages. */
    public static <S extends LessonStage> ListCellRenderer<S> renderer() {
        return (l, s, i, selected, focus) -> label(s, selected);
    }

    static JLabel label(LessonStage s, boolean selected) {
        JLabel l = new JLabel(s.number() + ". " + s.title());
        l.setBorder(BorderFactory.createEmptyBorder(4, 8, 4, 8));
        l.setOpaque(selected);
        if (selected) l.setBackground(new Color(0xC8D8F0));
        return l;
    }
}
