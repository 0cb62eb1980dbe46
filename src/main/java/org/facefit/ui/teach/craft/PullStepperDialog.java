package org.facefit.ui.teach.craft;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.ListSelectionModel;
import javax.swing.table.DefaultTableModel;
import org.facefit.craft.PullStages;
import org.facefit.teach.StageTable;
import org.facefit.teach.craft.PullStage;
import org.facefit.teach.craft.PullTables;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.stepper.ReadableTable;
import org.facefit.ui.stepper.StageCell;
import org.facefit.ui.stepper.StageExport;
import org.facefit.ui.stepper.StagePicture;
import org.facefit.ui.stepper.StepperKeys;

/**
 * One pull step by step (the second paper's §3): a stage list and Previous/Next (buttons, ← → ↑ ↓,
 * Page Up/Down, Home/End from the moment it opens; Escape closes), the stage's picture
 * ({@link PullPainter}), its explanation and equation, its numbers ({@link PullTables}) and Export
 * (PNG + CSV of the stage or of all, {@link PullExporter}). The stages are computed before the window
 * opens ({@link PullStages}), so it has nothing to load.
 */
public final class PullStepperDialog extends JDialog {
    private static final String TITLE = "One pull step by step (paper 001, §3)";

    private final PullPainter painter;
    private PullStage stage = PullStage.SOI;
    private final JList<PullStage> list = new JList<>(PullStage.values());
    private final JEditorPane text = new JEditorPane("text/html", "");
    private final DefaultTableModel table = new DefaultTableModel();
    private final JLabel position = new JLabel();
    private final StagePicture canvas;
    private final JButton prev = new JButton("◀ Previous"), next = new JButton("Next ▶"), export = new JButton("Export stage…"),
            exportAll = new JButton("Export all…");

    /**
     * Opens the stepper on a pull.
     *
     * @param what      what was pulled, for the title (e.g. "lower lip point 16 by 3.2 mm, global")
     * @param triangles the face's triangles
     * @param frame     the vertices the pictures are framed on (the face regions)
     */
    public static PullStepperDialog open(Window owner, PullStages stages, int[] triangles, int[] frame, String what) {
        PullStepperDialog d = new PullStepperDialog(owner, stages, triangles, frame, what);
        d.setVisible(true);
        d.canvas.requestFocusInWindow();
        return d;
    }

    public PullStepperDialog(Window owner, PullStages stages, int[] triangles, int[] frame, String what) {
        super(owner, TITLE + " — " + what, ModalityType.MODELESS);
        setName("craft.stepper");
        painter = new PullPainter(stages, triangles, frame);
        canvas = new StagePicture(new Dimension(960, 600), (w, h) -> painter.render(stage, w, h), position::getText);
        canvas.setName("craft.stepper.picture");
        canvas.setToolTipText("The stage's picture: ← → (or ↑ ↓, Page Up/Down) step, Home/End first/last stage, Escape closes");
        text.setEditable(false);
        text.setFocusable(false);
        text.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        text.setToolTipText("What this stage does, citing the paper's section and equation");
        ReadableTable grid = new ReadableTable(table);
        grid.setFocusable(false);
        JSplitPane side = new JSplitPane(JSplitPane.VERTICAL_SPLIT, new JScrollPane(text), new JScrollPane(grid));
        side.setResizeWeight(0.5);
        side.setPreferredSize(new Dimension(380, 640));
        side.setFocusable(false);
        JSplitPane main = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, canvas, side);
        main.setResizeWeight(1);
        main.setFocusable(false);
        list.setName("craft.stepper.stages");
        list.setFocusable(false);
        list.setToolTipText("The stages of the pull: click one to show it");
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setCellRenderer(StageCell.renderer());
        list.addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting() && list.getSelectedValue() != null && list.getSelectedValue() != stage) {
                setStage(list.getSelectedValue());
            }
        });
        prev.setToolTipText("The stage before (← ↑ Page Up; Home: the first)");
        next.setToolTipText("The next stage (→ ↓ Page Down; End: the last)");
        export.setToolTipText("Write this stage's picture (PNG) and numbers (CSV) into a folder");
        exportAll.setToolTipText("Write every stage's picture (PNG) and numbers (CSV) into a folder");
        position.setToolTipText("The stage shown and how many there are");
        JPanel buttons = new JPanel();
        for (JComponent c : new JComponent[] {prev, position, next, export, exportAll}) buttons.add(c);
        for (JButton b : new JButton[] {prev, next, export, exportAll}) b.setFocusable(false);
        prev.setName("craft.stepper.previous");
        next.setName("craft.stepper.next");
        getContentPane().add(new JScrollPane(list), BorderLayout.WEST);
        getContentPane().add(main, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        prev.addActionListener(e -> previous());
        next.addActionListener(e -> next());
        export.addActionListener(e -> chooseAndExport(false));
        exportAll.addActionListener(e -> chooseAndExport(true));
        PullStage[] all = PullStage.values();
        StepperKeys.install(getRootPane(), canvas, new StepperKeys.Actions(this::previous, this::next, () -> setStage(all[0]),
                () -> setStage(all[all.length - 1]), this::dispose));
        setStage(stage);
        pack();
        setLocationRelativeTo(owner);
    }

    public PullStage stage() { return stage; }

    public void next() { if (stage.ordinal() + 1 < PullStage.values().length) setStage(PullStage.values()[stage.ordinal() + 1]); }

    public void previous() { if (stage.ordinal() > 0) setStage(PullStage.values()[stage.ordinal() - 1]); }

    public void setStage(PullStage s) {
        stage = s;
        list.setSelectedValue(s, true);
        text.setText(s.html());
        text.setCaretPosition(0);
        StageTable t = PullTables.of(s, painter.stages());
        table.setDataVector(t.rows().stream().map(r -> r.toArray()).toArray(Object[][]::new), t.header().toArray());
        position.setText(s.number() + " / " + PullStage.values().length + ": " + s.title());
        prev.setEnabled(s.ordinal() > 0);
        next.setEnabled(s.ordinal() + 1 < PullStage.values().length);
        canvas.refresh();
    }

    /** The rows of the shown stage's table. */
    public int tableRows() { return table.getRowCount(); }

    /** The picture currently shown (canvas size). */
    public BufferedImage canvasImage() { return canvas.image(); }

    /** The component the picture is drawn on. */
    public JComponent canvas() { return canvas; }

    private void chooseAndExport(boolean all) {
        Path dir = StageExport.chooseFolder(this, stage, all);
        if (dir == null) return;
        try {
            List<Path> w = exportFiles(dir, all);
            position.setText("exported " + w.size() * 2 + " files to " + dir);
        } catch (IOException e) {
            String msg = "Export failed: " + e.getMessage();
            if (!Dialogs.current().error(this, "Pull stepper", msg)) position.setText(msg);
        }
    }

    /** Exports the current stage (or all) into dir as PNG + CSV; returns the PNG files written. */
    public List<Path> exportFiles(Path dir, boolean all) throws IOException {
        List<StageExport.Written<PullStage>> w = all ? PullExporter.exportAll(painter, dir)
                : List.of(PullExporter.export(stage, painter, dir));
        return w.stream().map(StageExport.Written::png).toList();
    }
}
