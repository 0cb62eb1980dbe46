package org.facefit.ui.paint;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.job.PaintedFace;
import org.facefit.teach.paint.PaintStage;
import org.facefit.teach.paint.PaintStagePictures;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.stepper.StagePicture;
import org.facefit.ui.stepper.StepperKeys;

/**
 * The stages of one painting as a stepper (crafting paper §4): per component A, A′, B, the search (the source map in
 * false colour) and B′, then the blended texture — {@link PaintStagePictures#count} steps in all, component after
 * component. Previous/Next (buttons and the stepper keys: ← → Page Up/Down, Home/End, Escape closes), a component
 * chooser that jumps to the same stage of another component, the stage's explanation and equation, and Export
 * (the stage or all of them as PNG).
 */
public final class PaintStepperDialog extends JDialog {
    private static final int PER = PaintStage.values().length - 1;

    private final PaintedFace painting;
    private final int steps;
    private int step;
    private final JEditorPane text = new JEditorPane("text/html", "");
    private final JLabel position = new JLabel();
    private final JComboBox<String> component = new JComboBox<>();
    private final StagePicture picture;
    private final JButton prev = new JButton("◀ Previous"), next = new JButton("Next ▶"), export = new JButton("Export stage…"),
            exportAll = new JButton("Export all…");

    public PaintStepperDialog(Window owner, PaintedFace painting) {
        super(owner, "Painting stages — facial texture analogies (paper 001, §4)", ModalityType.MODELESS);
        this.painting = painting;
        this.steps = PaintStagePictures.count(painting.components().size());
        picture = new StagePicture(new Dimension(960, 520), this::render, () -> "");
        for (PaintedFace.Component c : painting.components()) component.addItem(c.name());
        component.setFocusable(false);
        component.addActionListener(e -> {
            int k = component.getSelectedIndex();
            if (k >= 0 && k != componentIndex() && stage() != PaintStage.TEXTURE) show(k * PER + stage().ordinal());
        });
        text.setEditable(false);
        text.setFocusable(false);
        text.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        JScrollPane side = new JScrollPane(text);
        side.setPreferredSize(new Dimension(340, 520));
        JSplitPane main = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, picture, side);
        main.setResizeWeight(1);
        JPanel buttons = new JPanel();
        buttons.add(new JLabel("Component:"));
        for (JComponent c : new JComponent[] {component, prev, position, next, export, exportAll}) buttons.add(c);
        for (JButton b : new JButton[] {prev, next, export, exportAll}) b.setFocusable(false);
        prev.addActionListener(e -> previous());
        next.addActionListener(e -> next());
        export.addActionListener(e -> chooseAndExport(false));
        exportAll.addActionListener(e -> chooseAndExport(true));
        getContentPane().add(main, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        StepperKeys.install(getRootPane(), picture, new StepperKeys.Actions(this::previous, this::next, () -> show(0),
                () -> show(steps - 1), this::dispose));
        show(0);
        pack();
        setLocationRelativeTo(owner);
    }

    /** How many steps: five per component and the texture. */
    public int steps() { return steps; }

    /** The current step, 0-based. */
    public int step() { return step; }

    /** The current step's stage. */
    public PaintStage stage() {
        return step == steps - 1 ? PaintStage.TEXTURE : PaintStage.values()[step % PER];
    }

    private int componentIndex() {
        return step == steps - 1 ? component.getSelectedIndex() : step / PER;
    }

    public void next() { if (step + 1 < steps) show(step + 1); }

    public void previous() { if (step > 0) show(step - 1); }

    /** Shows step {@code i} (0-based). */
    public void show(int i) {
        step = Math.max(0, Math.min(steps - 1, i));
        PaintStage s = stage();
        String name = painting.components().get(Math.max(0, componentIndex())).name();
        if (s != PaintStage.TEXTURE && component.getSelectedIndex() != step / PER) component.setSelectedIndex(step / PER);
        text.setText(s.html(name));
        text.setCaretPosition(0);
        position.setText((step + 1) + " / " + steps + ": " + s.title() + (s.perComponent() ? " — " + name : ""));
        prev.setEnabled(step > 0);
        next.setEnabled(step + 1 < steps);
        picture.refresh();
    }

    private BufferedImage render(int w, int h) {
        BufferedImage src = ImageFiles.toBufferedImage(PaintStagePictures.render(painting, stage(), Math.max(0, componentIndex())));
        double f = Math.min((double) w / src.getWidth(), (double) h / src.getHeight());
        int dw = (int) (src.getWidth() * f), dh = (int) (src.getHeight() * f);
        BufferedImage out = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        g.setColor(getBackground());
        g.fillRect(0, 0, w, h);
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(src, (w - dw) / 2, (h - dh) / 2, dw, dh, null);
        g.dispose();
        return out;
    }

    /** The picture shown (tests). */
    public BufferedImage pictureImage() { return picture.image(); }

    private void chooseAndExport(boolean all) {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle(all ? "Export all stages to folder" : "Export this stage to folder");
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showSaveDialog(this) != JFileChooser.APPROVE_OPTION) return;
        try {
            List<Path> w = export(fc.getSelectedFile().toPath(), all);
            position.setText("exported " + w.size() + " PNG files to " + fc.getSelectedFile());
        } catch (IOException e) {
            String msg = "Export failed: " + e.getMessage();
            if (!Dialogs.current().error(this, "Painting stages", msg)) position.setText(msg);
        }
    }

    /** Exports the current stage (or all) into {@code dir} as PNG; returns the files written. */
    public List<Path> export(Path dir, boolean all) throws IOException {
        if (all) return PaintStagePictures.exportAll(painting, dir);
        java.nio.file.Files.createDirectories(dir);
        int k = Math.max(0, componentIndex());
        Path f = dir.resolve(stage().fileStem(painting.components().get(k).name()) + ".png");
        ImageFiles.writePng(PaintStagePictures.render(painting, stage(), k), f);
        return List.of(f);
    }
}
