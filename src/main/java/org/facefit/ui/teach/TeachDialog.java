package org.facefit.ui.teach;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.EventQueue;
import java.awt.Window;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.function.Consumer;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.table.DefaultTableModel;

import org.facefit.project.Project;
import org.facefit.teach.Stage;
import org.facefit.teach.StageFile;
import org.facefit.teach.StageTable;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachJob;
import org.facefit.teach.TeachPipeline;
import org.facefit.ui.stepper.ReadableTable;
import org.facefit.ui.stepper.StageExport;
import org.facefit.ui.stepper.StagePicture;
import org.facefit.ui.stepper.StepperKeys;

/**
 * The teaching stepper: walks through the mapping of the current project stage by
 * stage — a 2D picture ({@link StagePainter}), the explanation and equation (HTML), the stage's
 * numbers (table) — with Previous/Next (buttons, ←/→, Page Up/Down, Home/End) and Export (PNG + CSV
 * of the stage, or of all stages, into a chosen folder). In the flattened, weights and transfer
 * stages a click on the flattened disc chooses the vertex whose weights are shown.
 */
public final class TeachDialog extends JDialog {
    private TeachData data;
    private StagePainter painter;
    private Stage stage = Stage.FEATURES;
    private final StagePicture canvas = new StagePicture(new Dimension(1000, 640),
            (w, h) -> painter == null ? null : painter.render(stage, w, h), () -> "computing the mapping…");
    private final JEditorPane text = new JEditorPane("text/html", "");
    private final DefaultTableModel table = new DefaultTableModel();
    private final JLabel position = new JLabel();
    private final JButton prev = new JButton("◀ Previous"), next = new JButton("Next ▶"),
            export = new JButton("Export stage…"), exportAll = new JButton("Export all…");
    private final CountDownLatch ready = new CountDownLatch(1);
    private Consumer<String> errors = msg -> JOptionPane.showMessageDialog(this, msg, "Teaching stepper", JOptionPane.ERROR_MESSAGE);

    /** A stepper that computes the project's stages in the background and shows them when done. */
    public static TeachDialog open(Window owner, Project project) {
        TeachDialog d = new TeachDialog(owner);
        d.setVisible(true);
        TeachJob.start(project, EventQueue::invokeLater, d::setData, problem -> {
            d.position.setText("cannot map this project: " + problem);
            d.errors.accept("Cannot map this project: " + problem);
        });
        return d;
    }

    public TeachDialog(Window owner) {
        super(owner, "Teaching stepper — FaceFit mapping (§4.3–4.5)", ModalityType.MODELESS);
        text.setEditable(false);
        text.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        ReadableTable grid = new ReadableTable(table);
        JSplitPane side = new JSplitPane(JSplitPane.VERTICAL_SPLIT, new JScrollPane(text), new JScrollPane(grid));
        side.setResizeWeight(0.55);
        side.setPreferredSize(new Dimension(380, 700));
        side.setMinimumSize(new Dimension(300, 200));
        JSplitPane main = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, canvas, side);
        main.setResizeWeight(1);
        // Previous and Next stay where they are whatever the stage's title; the keys do the stepping, so
        // the buttons take no focus from the picture.
        JPanel nav = new JPanel(new FlowLayout(FlowLayout.LEFT));
        nav.add(prev);
        nav.add(next);
        JPanel files = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        files.add(export);
        files.add(exportAll);
        JPanel buttons = new JPanel(new BorderLayout());
        buttons.add(nav, BorderLayout.WEST);
        buttons.add(position, BorderLayout.CENTER);
        buttons.add(files, BorderLayout.EAST);
        position.setMinimumSize(new Dimension(0, 0));
        for (JButton b : new JButton[] {prev, next, export, exportAll}) b.setFocusable(false);
        prev.setToolTipText("The stage before (← ↑ Page Up; Home: the first)");
        next.setToolTipText("The next stage (→ ↓ Page Down; End: the last)");
        export.setToolTipText("Write this stage's picture (PNG) and numbers (CSV) into a folder");
        exportAll.setToolTipText("Write every stage's picture and numbers into a folder");
        canvas.setToolTipText("The stage's picture; in the flattened, weights and transfer stages a click chooses a vertex");
        getContentPane().add(main, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        prev.addActionListener(e -> previous());
        next.addActionListener(e -> next());
        export.addActionListener(e -> chooseAndExport(false));
        exportAll.addActionListener(e -> chooseAndExport(true));
        StepperKeys.install(getRootPane(), canvas, new StepperKeys.Actions(this::previous, this::next,
                () -> setStage(Stage.values()[0]), () -> setStage(Stage.values()[Stage.values().length - 1]), this::dispose));
        canvas.addMouseListener(new MouseAdapter() {
            @Override public void mouseClicked(MouseEvent e) { pick(e.getX(), e.getY()); }
        });
        position.setText("computing the mapping…");
        enableButtons();
        pack();
        setLocationRelativeTo(owner);
        // The keys work from the moment the window opens: the picture has the focus, not the text or the table.
        setFocusTraversalPolicy(new javax.swing.LayoutFocusTraversalPolicy() {
            @Override
            public java.awt.Component getInitialComponent(java.awt.Window w) { return canvas; }
        });
    }

    /** Shows computed data (event thread). */
    public void setData(TeachData d) {
        data = d;
        painter = new StagePainter(d);
        setStage(stage);
        ready.countDown();
    }

    public TeachData data() { return data; }
    public Stage stage() { return stage; }
    /** Counts down once data is shown. */
    public CountDownLatch ready() { return ready; }
    /** Errors go here instead of a dialog (tests). */
    public void onError(Consumer<String> c) { errors = c; }

    public void next() { if (stage.ordinal() + 1 < Stage.values().length) setStage(Stage.values()[stage.ordinal() + 1]); }
    public void previous() { if (stage.ordinal() > 0) setStage(Stage.values()[stage.ordinal() - 1]); }

    public void setStage(Stage s) {
        stage = s;
        text.setText(s.html(data));
        text.setCaretPosition(0);
        if (data != null) {
            StageTable t = StageTable.of(s, data);
            table.setDataVector(t.rows().stream().map(r -> r.toArray()).toArray(Object[][]::new), t.header().toArray());
            position.setText(s.number() + " / " + Stage.values().length + ": " + s.title()
                    + (s == Stage.WEIGHTS || s == Stage.TRANSFER || s == Stage.FLATTENED ? "  (click a vertex)" : ""));
            position.setToolTipText(position.getText());
        }
        enableButtons();
        canvas.refresh();
    }

    private void enableButtons() {
        prev.setEnabled(data != null && stage.ordinal() > 0);
        next.setEnabled(data != null && stage.ordinal() + 1 < Stage.values().length);
        export.setEnabled(data != null);
        exportAll.setEnabled(data != null);
    }

    private void pick(int x, int y) {
        if (data == null || !(stage == Stage.FLATTENED || stage == Stage.WEIGHTS || stage == Stage.TRANSFER)) return;
        int v = painter.pickFlatVertex(stage, canvas.getWidth(), canvas.getHeight(), x, y, 12);
        if (v < 0) return;
        chooseVertex(v);
    }

    /** Shows the weights and transfer of another interior vertex. */
    public void chooseVertex(int v) {
        setData(TeachPipeline.withVertex(data, v));
    }

    private void chooseAndExport(boolean all) {
        Path dir = StageExport.chooseFolder(this, stage, all);
        if (dir == null) return;
        try {
            List<StageFile> w = export(dir, all);
            position.setText("exported " + w.size() * 2 + " files to " + dir);
        } catch (Exception e) {
            errors.accept("Export failed: " + e.getMessage());
        }
    }

    /** Exports the current stage (or all) into dir. */
    public List<StageFile> export(Path dir, boolean all) throws IOException {
        return all ? StageExporter.exportAll(data, dir) : List.of(StageExporter.export(stage, data, painter, dir));
    }

    /** The Next button (tests: it stays where it is from stage to stage). */
    JButton nextButton() { return next; }

    /** The picture currently shown (canvas size). */
    public BufferedImage canvasImage() { return canvas.image(); }
}
