package org.facefit.ui.paint;

import java.awt.BorderLayout;
import java.awt.GridBagConstraints;
import java.awt.GridBagLayout;
import java.awt.Insets;
import java.awt.Window;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingWorker;
import org.facefit.paint.AnalogyCancelledException;
import org.facefit.paint.AnalogyInputException;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.job.FacePaint;
import org.facefit.paint.job.FacePaints;
import org.facefit.paint.job.PaintExample;
import org.facefit.paint.job.PaintFace;
import org.facefit.paint.job.PaintInputException;
import org.facefit.paint.job.PaintSettings;
import org.facefit.paint.job.PaintedFace;
import org.facefit.ui.doc.Dialogs;

/**
 * Paint from photo: choose the example (the embedded portrait, a photo or a project) and the face (the standard face,
 * a face mesh of the reference topology or a craft output folder), then Paint. The painting runs off the event thread
 * with a progress bar; Cancel stops it within one progress report (nothing changes); Close (when idle) closes. A
 * painting that succeeds goes to {@code onPainted} on the event thread; a failure is one line, in the dialog and in an
 * error box.
 */
public final class PaintDialog extends JDialog {
    static final String TITLE = "Paint from photo";
    private static final String EMBEDDED = "Embedded portrait", STANDARD = "Standard face", CRAFTED = "Crafted face (this project)";

    /**
     * A painting done, and what it was painted from.
     *
     * @param painted  the painting
     * @param example  the example photo or project chosen, null for the embedded portrait
     * @param face     the face chosen: {@code "standard face"}, {@code "crafted face"} or the file
     * @param settings the sizes and parameters
     * @param method   the painting's method, one line
     */
    public record Result(PaintedFace painted, Path example, String face, PaintSettings settings, String method) {
    }

    private final JComboBox<String> example = new JComboBox<>(new String[] {EMBEDDED});
    private final JComboBox<String> face = new JComboBox<>(new String[] {STANDARD});
    private final JProgressBar bar = new JProgressBar(0, 1000);
    private final JLabel status = new JLabel("Choose the example photo and the face, then Paint.");
    private final JButton paint = new JButton("Paint"), cancel = new JButton("Close");
    private final Consumer<Result> onPainted;
    private final Supplier<Optional<double[]>> crafted;
    private PaintSettings settings = PaintSettings.defaults();
    private volatile boolean cancelRequested;
    private SwingWorker<PaintedFace, long[]> worker;
    private CountDownLatch firstProgress = new CountDownLatch(1), ended = new CountDownLatch(1);

    /**
     * @param crafted the project's crafted face (its positions) if it has one: offered first as the face to paint
     */
    public PaintDialog(Window owner, Supplier<Optional<double[]>> crafted, Consumer<Result> onPainted) {
        super(owner, TITLE, ModalityType.MODELESS);
        this.onPainted = onPainted;
        this.crafted = crafted;
        refreshFaces();
        JPanel form = new JPanel(new GridBagLayout());
        form.setBorder(BorderFactory.createEmptyBorder(10, 10, 4, 10));
        JButton chooseExample = new JButton("Choose…"), chooseFace = new JButton("Choose…");
        row(form, 0, "Example photo or project:", example, chooseExample);
        row(form, 1, "Face (mesh or craft folder):", face, chooseFace);
        chooseExample.addActionListener(e -> choose(example, JFileChooser.FILES_ONLY));
        example.setToolTipText("The photo (or a project's photo) whose face is painted onto the face below");
        face.setToolTipText("The face painted: the standard face, a mesh file or a craft folder");
        chooseExample.setToolTipText("Choose a photo or a project file");
        chooseFace.setToolTipText("Choose a mesh file or a craft folder");
        paint.setToolTipText("Paint the face from the photo in the background; Undo takes the result back");
        cancel.setToolTipText("Close this window; while painting, stop it (nothing changes)");
        chooseFace.addActionListener(e -> choose(face, JFileChooser.FILES_AND_DIRECTORIES));
        JPanel bottom = new JPanel(new BorderLayout(6, 6));
        bottom.setBorder(BorderFactory.createEmptyBorder(4, 10, 10, 10));
        bar.setStringPainted(true);
        bar.setString("");
        JPanel buttons = new JPanel();
        buttons.add(paint);
        buttons.add(cancel);
        bottom.add(bar, BorderLayout.NORTH);
        bottom.add(status, BorderLayout.CENTER);
        bottom.add(buttons, BorderLayout.SOUTH);
        getContentPane().add(form, BorderLayout.CENTER);
        getContentPane().add(bottom, BorderLayout.SOUTH);
        paint.addActionListener(e -> start());
        cancel.addActionListener(e -> {
            if (running()) cancelRequested = true;
            else dispose();
        });
        getRootPane().setDefaultButton(paint);
        pack();
        setLocationRelativeTo(owner);
    }

    private static void row(JPanel p, int y, String label, JComboBox<String> box, JButton choose) {
        GridBagConstraints c = new GridBagConstraints();
        c.gridy = y;
        c.insets = new Insets(3, 3, 3, 3);
        c.anchor = GridBagConstraints.WEST;
        p.add(new JLabel(label), c);
        c.fill = GridBagConstraints.HORIZONTAL;
        c.weightx = 1;
        box.setPrototypeDisplayValue("/a/rather/long/folder/and/file/name.facefit.json");
        p.add(box, c);
        c.fill = GridBagConstraints.NONE;
        c.weightx = 0;
        p.add(choose, c);
    }

    private void choose(JComboBox<String> box, int mode) {
        JFileChooser fc = new JFileChooser();
        fc.setFileSelectionMode(mode);
        if (fc.showOpenDialog(this) != JFileChooser.APPROVE_OPTION) return;
        select(box, fc.getSelectedFile().toPath());
    }

    private static void select(JComboBox<String> box, Path p) {
        String s = p.toAbsolutePath().normalize().toString();
        for (int i = 0; i < box.getItemCount(); i++) {
            if (box.getItemAt(i).equals(s)) {
                box.setSelectedIndex(i);
                return;
            }
        }
        box.addItem(s);
        box.setSelectedItem(s);
    }

    /** Offers the project's crafted face (chosen) when it has one, and takes it away when it has none. */
    public void refreshFaces() {
        boolean has = crafted.get().isPresent();
        boolean offered = face.getItemCount() > 0 && CRAFTED.equals(face.getItemAt(0));
        if (has && !offered) {
            face.insertItemAt(CRAFTED, 0);
            face.setSelectedIndex(0);
        } else if (!has && offered) {
            face.removeItemAt(0);
        }
    }

    /** Chooses the example: a photo or a project file, or null for the embedded portrait. */
    public void setExample(Path p) {
        if (p == null) example.setSelectedItem(EMBEDDED);
        else select(example, p);
    }

    /** Chooses the face: a mesh file or a craft output folder, or null for the standard face. */
    public void setFace(Path p) {
        if (p == null) face.setSelectedItem(STANDARD);
        else select(face, p);
    }

    /** Chooses the project's crafted face (when it has one). */
    public void setCraftedFace() {
        refreshFaces();
        face.setSelectedItem(CRAFTED);
    }

    /** Sizes and parameters of the next painting. */
    public void setSettings(PaintSettings s) {
        settings = s;
    }

    /** Starts painting (event thread); ignored while a painting runs. */
    public void start() {
        if (running()) return;
        cancelRequested = false;
        firstProgress = new CountDownLatch(1);
        ended = new CountDownLatch(1);
        String ex = (String) example.getSelectedItem(), fc = (String) face.getSelectedItem();
        PaintSettings s = settings;
        FacePaint painter = FacePaints.standard();
        double[] craftedFace = CRAFTED.equals(fc) ? crafted.get().orElse(null) : null;
        if (CRAFTED.equals(fc) && craftedFace == null) {
            failed(new PaintInputException("the project has no crafted face any more: choose another face"));
            firstProgress.countDown();
            ended.countDown();
            return;
        }
        paint.setEnabled(false);
        cancel.setText("Cancel");
        bar.setValue(0);
        bar.setString("");
        status.setText("Finding the face on the photo…");
        worker = new SwingWorker<>() {
            @Override
            protected PaintedFace doInBackground() throws IOException {
                PaintExample e = EMBEDDED.equals(ex) ? PaintExample.embedded() : PaintExample.read(Path.of(ex));
                if (cancelRequested) throw new AnalogyCancelledException();
                PaintFace f;
                if (craftedFace != null) {
                    f = PaintFace.crafted(craftedFace);
                } else {
                    Path fp = STANDARD.equals(fc) ? null : Path.of(fc);
                    f = fp == null ? PaintFace.standard() : Files.isDirectory(fp) ? PaintFace.readCraft(fp) : PaintFace.read(fp);
                }
                return painter.paint(e, f, s, new AnalogyMonitor() {
                    @Override
                    public void progress(long done, long total) {
                        publish(new long[] {done, total});
                    }

                    @Override
                    public boolean cancelled() {
                        return cancelRequested;
                    }
                });
            }

            @Override
            protected void process(List<long[]> chunks) {
                long[] last = chunks.get(chunks.size() - 1);
                int v = (int) Math.round(1000.0 * last[0] / Math.max(1, last[1]));
                bar.setValue(v);
                bar.setString(String.format(Locale.ROOT, "%.0f %%", v / 10.0));
                status.setText(cancelRequested ? "Cancelling…" : "Painting the face components…");
                firstProgress.countDown();
            }

            @Override
            protected void done() {
                paint.setEnabled(true);
                cancel.setText("Close");
                try {
                    PaintedFace p = get();
                    bar.setValue(1000);
                    bar.setString("100 %");
                    status.setText("Painted " + p.components().size() + " components: the face is shown in the main view (Edit → Undo takes"
                            + " it back).");
                    String faceName = craftedFace != null ? "crafted face" : STANDARD.equals(fc) ? "standard face" : fc;
                    onPainted.accept(new Result(p, EMBEDDED.equals(ex) ? null : Path.of(ex), faceName, s, painter.describe()));
                } catch (ExecutionException e) {
                    failed(e.getCause());
                } catch (InterruptedException e) {
                    failed(e);
                } finally {
                    firstProgress.countDown();
                    ended.countDown();
                }
            }
        };
        worker.execute();
    }

    private void failed(Throwable c) {
        bar.setValue(0);
        bar.setString("");
        if (c instanceof AnalogyCancelledException) {
            status.setText("Cancelled: nothing changed.");
            return;
        }
        String msg = c instanceof IOException || c instanceof PaintInputException || c instanceof AnalogyInputException
                ? c.getMessage() : "cannot paint: " + c;
        status.setText(msg);
        Dialogs.current().error(this, TITLE, msg);
    }

    /** Whether a painting is running. */
    public boolean running() {
        return worker != null && !worker.isDone();
    }

    /** The status line (tests). */
    public String statusText() { return status.getText(); }

    JButton paintButton() { return paint; }

    JButton cancelButton() { return cancel; }

    JProgressBar progressBar() { return bar; }

    /** Counts down at the running painting's first progress report (or its end). */
    public CountDownLatch firstProgress() { return firstProgress; }

    /** Counts down when the running painting has ended and its callbacks have run. */
    public CountDownLatch ended() { return ended; }
}
