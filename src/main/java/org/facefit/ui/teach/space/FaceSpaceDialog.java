package org.facefit.ui.teach.space;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GridLayout;
import java.awt.Rectangle;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Hashtable;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;

import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.JEditorPane;
import javax.swing.JLabel;
import javax.swing.JList;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JScrollPane;
import javax.swing.JSlider;
import javax.swing.JSplitPane;
import javax.swing.JTable;
import javax.swing.ListSelectionModel;
import javax.swing.Scrollable;
import javax.swing.SwingWorker;
import javax.swing.table.DefaultTableModel;

import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.TargetLibrary;
import org.facefit.teach.StageTable;
import org.facefit.teach.space.FaceSpaceLesson;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.teach.space.FaceSpaceTables;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.stepper.StageCell;
import org.facefit.ui.stepper.StageExport;
import org.facefit.ui.stepper.StagePicture;
import org.facefit.ui.stepper.StepperKeys;

/**
 * The face-space lesson (the second paper's §2) as a stepper: a stage list and Previous/Next
 * (buttons, ←/→, Page Up/Down, Home/End; Escape closes), the stage's picture ({@link SpacePainter}),
 * its explanation and equation, its table, and Export (PNG + CSV of the stage or of all). In the mean
 * and modes stage a slider per kept mode (−3…+3 SD) of the global space or of a chosen region's space
 * re-shapes the face live; the proportion stage
 * measures the sliders' face. The default face space is loaded (built the first time) off the event
 * thread while a progress bar runs.
 */
public final class FaceSpaceDialog extends JDialog {
    private static final String TITLE = "Face-space lesson — crafting faces (paper 001, §2)";
    /** Slider steps per standard deviation. */
    static final int STEPS = 10;
    /** Sliders per row. */
    static final int PER_ROW = 6;

    private FaceSpaceStage stage = FaceSpaceStage.CURVES;
    private SpacePainter painter;
    private final JList<FaceSpaceStage> list = new JList<>(FaceSpaceStage.values());
    private final JEditorPane text = new JEditorPane("text/html", "");
    private final DefaultTableModel table = new DefaultTableModel();
    private final JLabel position = new JLabel();
    private final StagePicture canvas = new StagePicture(new Dimension(960, 600),
            (w, h) -> painter == null ? null : painter.render(stage, w, h), () -> position.getText());
    private final JProgressBar progress = new JProgressBar();
    private final JPanel sliderPanel = new JPanel(new BorderLayout());
    private final JPanel sliderGrid = new WidthTrackingPanel();
    private final JComboBox<String> level = new JComboBox<>();
    private final List<JSlider> sliders = new ArrayList<>();
    private final JButton prev = new JButton("◀ Previous"), next = new JButton("Next ▶"), reset = new JButton("Mean face"),
            export = new JButton("Export stage…"), exportAll = new JButton("Export all…");
    private final CountDownLatch ready = new CountDownLatch(1);

    /** A lesson window that loads the default face space in the background and shows it when done. */
    public static FaceSpaceDialog open(Window owner) {
        FaceSpaceDialog d = new FaceSpaceDialog(owner);
        d.setVisible(true);
        d.load();
        return d;
    }

    public FaceSpaceDialog(Window owner) {
        super(owner, TITLE, ModalityType.MODELESS);
        text.setEditable(false);
        // the explanation would take the arrows for its caret: the canvas keeps the focus instead
        text.setFocusable(false);
        text.setBorder(BorderFactory.createEmptyBorder(6, 8, 6, 8));
        JTable grid = new JTable(table);
        grid.setAutoResizeMode(JTable.AUTO_RESIZE_OFF);
        JSplitPane side = new JSplitPane(JSplitPane.VERTICAL_SPLIT, new JScrollPane(text), new JScrollPane(grid));
        side.setResizeWeight(0.5);
        side.setPreferredSize(new Dimension(360, 700));
        side.setMinimumSize(new Dimension(260, 200));
        JPanel view = new JPanel(new BorderLayout());
        view.add(canvas, BorderLayout.CENTER);
        JPanel levelRow = new JPanel();
        levelRow.add(new JLabel("Sliders for the modes of:"));
        levelRow.add(level);
        level.setFocusable(false);
        level.setToolTipText("Which face space the sliders move: the whole face or one region's own modes");
        level.addActionListener(e -> levelChosen());
        JScrollPane sliderScroll = new JScrollPane(sliderGrid, JScrollPane.VERTICAL_SCROLLBAR_AS_NEEDED,
                JScrollPane.HORIZONTAL_SCROLLBAR_NEVER);
        sliderScroll.setPreferredSize(new Dimension(900, 150));
        sliderScroll.getVerticalScrollBar().setUnitIncrement(24);
        sliderPanel.add(levelRow, BorderLayout.NORTH);
        sliderPanel.add(sliderScroll, BorderLayout.CENTER);
        view.add(sliderPanel, BorderLayout.SOUTH);
        JSplitPane main = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, view, side);
        main.setResizeWeight(1);
        // arrows step the stages through the window's bindings, so the list and sliders take no focus
        list.setFocusable(false);
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setCellRenderer(StageCell.renderer());
        list.addListSelectionListener(e -> {
            if (!e.getValueIsAdjusting() && list.getSelectedValue() != null && list.getSelectedValue() != stage) {
                setStage(list.getSelectedValue());
            }
        });
        JPanel buttons = new JPanel();
        for (JComponent c : new JComponent[] {prev, position, next, reset, export, exportAll, progress}) buttons.add(c);
        for (JButton b : new JButton[] {prev, next, reset, export, exportAll}) b.setFocusable(false);
        prev.setToolTipText("The stage before (← ↑ Page Up)");
        next.setToolTipText("The next stage (→ ↓ Page Down)");
        reset.setToolTipText("Every slider back to 0: the mean face");
        export.setToolTipText("Write this stage's picture (PNG) and numbers (CSV) into a folder");
        exportAll.setToolTipText("Write every stage's picture and numbers into a folder");
        getContentPane().add(new JScrollPane(list), BorderLayout.WEST);
        getContentPane().add(main, BorderLayout.CENTER);
        getContentPane().add(buttons, BorderLayout.SOUTH);
        prev.addActionListener(e -> previous());
        next.addActionListener(e -> next());
        reset.addActionListener(e -> resetModes());
        export.addActionListener(e -> chooseAndExport(false));
        exportAll.addActionListener(e -> chooseAndExport(true));
        FaceSpaceStage[] stages = FaceSpaceStage.values();
        StepperKeys.install(getRootPane(), canvas, new StepperKeys.Actions(this::previous, this::next,
                () -> setStage(stages[0]), () -> setStage(stages[stages.length - 1]), this::dispose));
        text.setText(stage.html());
        sliderPanel.setVisible(false);
        enableButtons();
        pack();
        setLocationRelativeTo(owner);
    }

    /** Loads the default face space and the lesson off the event thread. */
    void load() {
        position.setText(FaceSpaces.isCached() ? "loading the default face space…"
                : "building the default face space (the first time takes a few seconds)…");
        progress.setIndeterminate(true);
        new SwingWorker<FaceSpaceLesson, Void>() {
            @Override protected FaceSpaceLesson doInBackground() throws IOException {
                return FaceSpaceLesson.defaults(TargetLibrary.embedded());
            }

            @Override protected void done() {
                progress.setIndeterminate(false);
                progress.setVisible(false);
                try {
                    setLesson(get());
                } catch (InterruptedException | ExecutionException e) {
                    Throwable c = e.getCause() != null ? e.getCause() : e;
                    String msg = "Cannot load the face space: " + c.getMessage();
                    position.setText(msg);
                    Dialogs.current().error(FaceSpaceDialog.this, "Face-space lesson", msg);
                }
            }
        }.execute();
    }

    /** Shows a lesson (event thread): sliders for its first global modes, the current stage drawn. */
    public void setLesson(FaceSpaceLesson lesson) {
        painter = new SpacePainter(lesson, new ModeSliders(lesson.space(), lesson.reference(), Integer.MAX_VALUE));
        level.removeAllItems();
        level.addItem("global");
        for (FaceRegion r : FaceRegion.values()) level.addItem(r.name().toLowerCase(Locale.ROOT).replace('_', ' '));
        level.setSelectedIndex(0);
        buildSliders();
        progress.setVisible(false);
        setStage(stage);
        ready.countDown();
    }

    /** A slider per kept mode of the selected level (global or a region), in rows of {@value #PER_ROW}. */
    private void buildSliders() {
        sliderGrid.removeAll();
        sliders.clear();
        ModeSliders ms = painter.sliders();
        PcaSpace g = ms.selectedSpace();
        int n = ms.count();
        sliderGrid.setLayout(new GridLayout(0, PER_ROW, 6, 0));
        Hashtable<Integer, JLabel> labels = new Hashtable<>();
        int limit = (int) ModeSliders.LIMIT;
        labels.put(-limit * STEPS, new JLabel("−" + limit + "σ"));
        labels.put(0, new JLabel("0"));
        labels.put(limit * STEPS, new JLabel("+" + limit + "σ"));
        for (int i = 0; i < n; i++) {
            int mode = i;
            JSlider s = new JSlider((int) (-ModeSliders.LIMIT * STEPS), (int) (ModeSliders.LIMIT * STEPS),
                    (int) Math.round(ms.get(i) * STEPS));
            s.setMajorTickSpacing(STEPS);
            s.setPaintTicks(true);
            s.setLabelTable(labels);
            s.setPaintLabels(true);
            s.setFocusable(false);
            s.setToolTipText(String.format(Locale.ROOT, "Weight of mode %d in standard deviations σ (±%d σ)", i + 1, limit));
            s.setBorder(BorderFactory.createTitledBorder(String.format(Locale.ROOT, "mode %d (%.0f%%)", i + 1,
                    100 * g.variance(i) / g.totalVariance())));
            s.addChangeListener(e -> {
                painter.sliders().set(mode, s.getValue() / (double) STEPS);
                canvas.refresh();
            });
            sliders.add(s);
            sliderGrid.add(s);
        }
        sliderPanel.revalidate();
        sliderPanel.repaint();
    }

    /**
     * Selects the level the sliders move (null: the global space) and shows a slider per kept mode
     * of it; every level keeps its values.
     */
    public void selectLevel(FaceRegion region) {
        level.setSelectedIndex(region == null ? 0 : 1 + region.ordinal());
    }

    private void levelChosen() {
        if (painter == null || level.getSelectedIndex() < 0) return;
        int i = level.getSelectedIndex();
        FaceRegion r = i == 0 ? null : FaceRegion.values()[i - 1];
        if (r == painter.sliders().selected() && !sliders.isEmpty()) return;
        painter.sliders().select(r);
        buildSliders();
        canvas.refresh();
    }

    public FaceSpaceStage stage() { return stage; }

    /** Counts down once a lesson is shown. */
    public CountDownLatch ready() { return ready; }

    /** The slider of mode i (0-based) of the selected level. */
    public JSlider modeSlider(int i) { return sliders.get(i); }

    /** Number of mode sliders (0 before a lesson is shown). */
    public int modeSliderCount() { return sliders.size(); }

    public void next() { if (stage.ordinal() + 1 < FaceSpaceStage.values().length) setStage(FaceSpaceStage.values()[stage.ordinal() + 1]); }

    public void previous() { if (stage.ordinal() > 0) setStage(FaceSpaceStage.values()[stage.ordinal() - 1]); }

    public void setStage(FaceSpaceStage s) {
        stage = s;
        list.setSelectedValue(s, true);
        text.setText(s.html());
        text.setCaretPosition(0);
        if (painter != null) {
            StageTable t = FaceSpaceTables.of(s, painter.lesson());
            table.setDataVector(t.rows().stream().map(r -> r.toArray()).toArray(Object[][]::new), t.header().toArray());
            position.setText(s.number() + " / " + FaceSpaceStage.values().length + ": " + s.title()
                    + (s == FaceSpaceStage.MODES ? "  (move the sliders)" : ""));
        }
        sliderPanel.setVisible(painter != null && s == FaceSpaceStage.MODES);
        enableButtons();
        canvas.refresh();
    }

    /** All mode sliders of every level back to zero: the mean face. */
    public void resetModes() {
        for (JSlider s : sliders) s.setValue(0);
        if (painter != null) painter.sliders().reset();
        canvas.refresh();
    }

    private void enableButtons() {
        boolean has = painter != null;
        prev.setEnabled(has && stage.ordinal() > 0);
        next.setEnabled(has && stage.ordinal() + 1 < FaceSpaceStage.values().length);
        reset.setEnabled(has);
        export.setEnabled(has);
        exportAll.setEnabled(has);
    }

    private void chooseAndExport(boolean all) {
        Path dir = StageExport.chooseFolder(this, stage, all);
        if (dir == null) return;
        try {
            List<StageExport.Written<FaceSpaceStage>> w = export(dir, all);
            position.setText("exported " + w.size() * 2 + " files to " + dir);
        } catch (IOException e) {
            String msg = "Export failed: " + e.getMessage();
            if (!Dialogs.current().error(this, "Face-space lesson", msg)) position.setText(msg);
        }
    }

    /** Exports the current stage (or all) into dir as PNG + CSV; returns the PNG files written. */
    public List<Path> exportFiles(Path dir, boolean all) throws IOException {
        return export(dir, all).stream().map(StageExport.Written::png).toList();
    }

    private List<StageExport.Written<FaceSpaceStage>> export(Path dir, boolean all) throws IOException {
        if (painter == null) throw new IOException("no lesson shown yet");
        return all ? SpaceExporter.exportAll(painter, dir) : List.of(SpaceExporter.export(stage, painter, dir));
    }

    /** The level chooser: index 0 the global space, 1 + r.ordinal() region r. */
    JComboBox<String> levelBox() { return level; }

    /** The component the stage's picture is drawn on (tests click it to focus the window). */
    JComponent canvas() { return canvas; }

    /** The picture currently shown (canvas size), or null before a lesson is shown. */
    public BufferedImage canvasImage() { return canvas.image(); }

    /** A panel that takes its scroll pane's width (rows wrap; only the height scrolls). */
    private static final class WidthTrackingPanel extends JPanel implements Scrollable {
        @Override public Dimension getPreferredScrollableViewportSize() { return getPreferredSize(); }

        @Override public int getScrollableUnitIncrement(Rectangle r, int orientation, int direction) { return 24; }

        @Override public int getScrollableBlockIncrement(Rectangle r, int orientation, int direction) { return r.height; }

        @Override public boolean getScrollableTracksViewportWidth() { return true; }

        @Override public boolean getScrollableTracksViewportHeight() { return false; }
    }
}
