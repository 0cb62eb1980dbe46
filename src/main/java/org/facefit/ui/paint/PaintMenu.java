package org.facefit.ui.paint;

import java.awt.Window;
import java.util.function.Consumer;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import org.facefit.paint.job.PaintedFace;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.ProjectDocument;

/**
 * The painting's menu items: "Paint from photo…" ({@link PaintDialog}; the result shown on the head in the main
 * view as one undoable step, {@link PaintedHeadEdit}) and "Painting stages…" ({@link PaintStepperDialog} on the
 * last painting).
 */
public final class PaintMenu {
    private final Window owner;
    private final HeadView view;
    private final ProjectDocument document;
    private final Consumer<String> status;
    private PaintDialog dialog;
    private PaintedFace last;

    public PaintMenu(Window owner, HeadView view, ProjectDocument document, Consumer<String> status) {
        this.owner = owner;
        this.view = view;
        this.document = document;
        this.status = status;
    }

    /** Adds the two items (after a separator) to {@code menu}; returns this. */
    public PaintMenu install(JMenu menu) {
        JMenuItem paint = new JMenuItem("Paint from photo…");
        paint.addActionListener(e -> openDialog());
        JMenuItem stages = new JMenuItem("Painting stages…");
        stages.addActionListener(e -> openStages());
        menu.addSeparator();
        menu.add(paint);
        menu.add(stages);
        return this;
    }

    /** Opens (or brings to front) the Paint from photo dialog. */
    public PaintDialog openDialog() {
        if (dialog == null || !dialog.isDisplayable()) dialog = new PaintDialog(owner, this::painted);
        dialog.setVisible(true);
        dialog.toFront();
        return dialog;
    }

    /** The stepper on the last painting, or null (and a message) before the first one. */
    public PaintStepperDialog openStages() {
        if (last == null) {
            String msg = "Nothing painted yet: use Paint from photo… first.";
            if (!Dialogs.current().error(owner, "Painting stages", msg)) status.accept(msg);
            return null;
        }
        PaintStepperDialog d = new PaintStepperDialog(owner, last);
        d.setVisible(true);
        return d;
    }

    /** The last painting shown, or null. */
    public PaintedFace last() { return last; }

    private void painted(PaintedFace p) {
        last = p;
        PaintedHeadEdit edit = new PaintedHeadEdit(view, p.mesh(), org.facefit.image.io.ImageFiles.toBufferedImage(p.texture()));
        edit.apply();
        document.postEdit(edit);
        status.accept("Painted the face from the photo (" + p.components().size() + " components); Undo takes it back,"
                + " Painting stages… shows how");
    }
}
