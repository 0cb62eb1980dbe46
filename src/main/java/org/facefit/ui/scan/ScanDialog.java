package org.facefit.ui.scan;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import java.awt.GridLayout;
import java.awt.Window;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.time.LocalDateTime;
import java.time.format.DateTimeFormatter;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.BoxLayout;
import javax.swing.JButton;
import javax.swing.JDialog;
import org.facefit.ui.doc.EscapeCloses;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JSpinner;
import javax.swing.JTextField;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import org.facefit.scanner.ScanStore;
import org.facefit.scanner.ScannerClient;
import org.facefit.scanner.SerialLink;
import org.facefit.ui.doc.Dialogs;

/**
 * Scan… : the connection, the scan folder and size, Scan / Resume / Discard / Cancel, a progress
 * bar and the live preview of the cylindrical texture and range map filling column by column as the
 * steps arrive (each already saved in the folder). A folder that holds a partial scan offers Resume
 * and Discard; a complete scan is never overwritten.
 */
public final class ScanDialog extends JDialog {
    private final ConnectionPanel connection = new ConnectionPanel();
    private final JTextField folder = new JTextField(34);
    private final JSpinner steps = new JSpinner(new SpinnerNumberModel(360, 4, 3600, 1));
    private final JSpinner rows = new JSpinner(new SpinnerNumberModel(256, 4, 1024, 1));
    private final JLabel folderState = new JLabel(" ");
    private final JButton scan = new JButton("Scan");
    private final JButton resume = new JButton("Resume");
    private final JButton discard = new JButton("Discard partial scan");
    private final JButton cancel = new JButton("Cancel scan");
    private final JButton close = new JButton("Close");
    private final JProgressBar progress = new JProgressBar();
    private final JLabel status = new JLabel("Ready");
    private final JLabel warnings = new JLabel(" ");
    private final AtomicInteger warningCount = new AtomicInteger();
    private final ImagePanel texturePanel;
    private final ImagePanel rangePanel;
    private final Timer repaint;
    private volatile ScanController controller;
    private Consumer<Path> onComplete = p -> { };
    private ScannerClient.Config config = ScannerClient.Config.DEFAULT;

    public ScanDialog(Window owner) {
        super(owner, "Scan a head", ModalityType.MODELESS);
        setDefaultCloseOperation(DO_NOTHING_ON_CLOSE);
        EscapeCloses.install(getRootPane(), this::closeIfIdle);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                closeIfIdle();
            }
        });
        texturePanel = new ImagePanel("Texture (360°, face in the middle)", this::preview, false);
        rangePanel = new ImagePanel("Range (red = far from the axis, black = no data)", this::preview, true);
        texturePanel.setName("scan.preview.texture");
        folder.setName("scan.folder");
        scan.setName("scan.start");
        resume.setName("scan.resume");
        discard.setName("scan.discard");
        cancel.setName("scan.cancel");
        steps.setToolTipText("Angular steps of the arm over one turn (360: one column of the texture per degree)");
        rows.setToolTipText("Samples along each column: the texture's height in pixels");
        scan.setToolTipText("Start a new scan into the folder (written to disk as it arrives)");
        resume.setToolTipText("Continue the partial scan in the folder from its last complete step");
        discard.setToolTipText("Delete the partial scan in the folder");
        cancel.setToolTipText("Stop the scan; what arrived stays in the folder and can be resumed");
        close.setToolTipText("Close this window (not while a scan runs: cancel it first)");
        progress.setName("scan.progress");
        status.setName("scan.status");
        progress.setStringPainted(true);
        progress.setString("");

        JPanel top = new JPanel();
        top.setLayout(new BoxLayout(top, BoxLayout.Y_AXIS));
        connection.setBorder(BorderFactory.createTitledBorder("Scanner"));
        top.add(connection);
        JPanel where = new JPanel(new FlowLayout(FlowLayout.LEFT, 6, 2));
        where.setBorder(BorderFactory.createTitledBorder("Scan"));
        where.add(new JLabel("Folder"));
        where.add(folder);
        JButton browse = new JButton("Browse…");
        browse.addActionListener(e -> browse());
        browse.setToolTipText("Choose the folder the scan is written to");
        where.add(browse);
        where.add(new JLabel("Steps"));
        where.add(steps);
        where.add(new JLabel("Rows"));
        where.add(rows);
        top.add(where);
        JPanel stateRow = new JPanel(new FlowLayout(FlowLayout.LEFT, 8, 0));
        folderState.setName("scan.folderState");
        stateRow.add(folderState);
        top.add(stateRow);

        JPanel previews = new JPanel(new GridLayout(2, 1, 0, 6));
        previews.add(texturePanel);
        previews.add(rangePanel);
        previews.setBorder(BorderFactory.createEmptyBorder(4, 8, 4, 8));

        JPanel south = new JPanel(new BorderLayout(6, 4));
        south.setBorder(BorderFactory.createEmptyBorder(4, 8, 8, 8));
        JPanel line = new JPanel(new BorderLayout(8, 0));
        line.add(progress, BorderLayout.CENTER);
        line.add(status, BorderLayout.EAST);
        south.add(line, BorderLayout.NORTH);
        south.add(warnings, BorderLayout.CENTER);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
        buttons.add(discard);
        buttons.add(resume);
        buttons.add(scan);
        buttons.add(cancel);
        buttons.add(close);
        south.add(buttons, BorderLayout.SOUTH);

        JPanel content = new JPanel(new BorderLayout());
        content.add(top, BorderLayout.NORTH);
        content.add(previews, BorderLayout.CENTER);
        content.add(south, BorderLayout.SOUTH);
        setContentPane(content);

        scan.addActionListener(e -> start(false));
        resume.addActionListener(e -> start(true));
        discard.addActionListener(e -> discardPartial());
        cancel.addActionListener(e -> {
            ScanController c = controller;
            if (c != null) {
                cancel.setEnabled(false);
                status.setText("Cancelling…");
                c.cancel();
            }
        });
        close.addActionListener(e -> closeIfIdle());
        folder.getDocument().addDocumentListener(new DocumentListener() {
            @Override public void insertUpdate(DocumentEvent e) { folderChanged(); }
            @Override public void removeUpdate(DocumentEvent e) { folderChanged(); }
            @Override public void changedUpdate(DocumentEvent e) { folderChanged(); }
        });
        repaint = new Timer(100, e -> {
            texturePanel.repaint();
            rangePanel.repaint();
        });
        folder.setText(defaultFolder().toString());
        setIdle(true);
        pack();
        setLocationRelativeTo(owner);
    }

    /** ~/facefit-scans/scan-YYYYMMDD-HHMMSS, next to the last scan folder if there was one. */
    static Path defaultFolder() {
        String last = ConnectionPanel.prefs().get("lastFolder", null);
        Path parent = last != null && Path.of(last).getParent() != null ? Path.of(last).getParent()
                : Path.of(System.getProperty("user.home"), "facefit-scans");
        return parent.resolve("scan-" + LocalDateTime.now().format(DateTimeFormatter.ofPattern("yyyyMMdd-HHmmss")));
    }

    /** Called with the folder when a scan completes (Fit head to scan can start from it). */
    public void onComplete(Consumer<Path> c) { onComplete = c; }

    ScanPreview preview() {
        ScanController c = controller;
        return c == null ? null : c.preview();
    }

    ScanController controller() { return controller; }
    ConnectionPanel connection() { return connection; }
    void setConfig(ScannerClient.Config c) { config = c; }

    void setFolder(Path p) { folder.setText(p.toString()); }

    void setScanSize(int s, int r) {
        steps.setValue(s);
        rows.setValue(r);
    }

    Path folder() { return Path.of(folder.getText().trim()); }

    private void browse() {
        JFileChooser fc = new JFileChooser(folder().getParent() != null ? folder().getParent().toFile() : null);
        fc.setDialogTitle("Scan folder (new, or one with a partial scan)");
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showDialog(this, "Choose") == JFileChooser.APPROVE_OPTION) folder.setText(fc.getSelectedFile().getPath());
    }

    /** What the folder holds decides which of Scan / Resume / Discard are possible. */
    private void folderChanged() {
        if (controller != null && controller.outcome() == null) return;
        setIdle(true);
    }

    private void setIdle(boolean idle) {
        connection.setBusy(!idle);
        folder.setEnabled(idle);
        steps.setEnabled(idle);
        rows.setEnabled(idle);
        cancel.setEnabled(!idle);
        close.setEnabled(idle);
        if (!idle) {
            scan.setEnabled(false);
            resume.setEnabled(false);
            discard.setEnabled(false);
            return;
        }
        String text = folder.getText().trim();
        boolean has = false, partial = false;
        if (!text.isEmpty()) {
            try {
                Path f = Path.of(text);
                if (ScanStore.exists(f)) {
                    has = true;
                    ScanStore s = ScanStore.open(f);
                    partial = s.missingSteps().length > 0;
                    folderState.setText(partial ? "partial scan: " + s.completeCount() + " of " + s.steps() + " steps"
                            : "complete scan (" + s.steps() + " × " + s.rows() + ")");
                } else {
                    folderState.setText("new scan");
                }
            } catch (IOException | RuntimeException e) {
                folderState.setText("✗ " + e.getMessage());
                has = true;
            }
        }
        scan.setEnabled(!text.isEmpty() && !has);
        resume.setEnabled(partial);
        discard.setEnabled(partial);
    }

    private void discardPartial() {
        Path f = folder();
        if (!Dialogs.current().confirm(this, "Discard partial scan", "Delete the partial scan in " + f + "?")) return;
        try {
            ScanStore.discard(f);
            status.setText("Discarded the partial scan");
        } catch (IOException e) {
            status.setText("✗ " + e.getMessage());
        }
        setIdle(true);
    }

    /** Starts a new scan (or the resume of the partial one) in the folder. */
    void start(boolean resumeIt) {
        SerialLink link;
        try {
            link = connection.open();
        } catch (IOException | RuntimeException e) {
            status.setText("✗ " + connection.portName() + ": "
                    + (e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage()));
            return;
        }
        connection.remember();
        ConnectionPanel.prefs().put("lastFolder", folder().toAbsolutePath().toString());
        warningCount.set(0);
        warnings.setText(" ");
        progress.setValue(0);
        progress.setString("");
        setIdle(false);
        ScanController.Job job = new ScanController.Job(folder(), (Integer) steps.getValue(), (Integer) rows.getValue(), resumeIt);
        controller = new ScanController(link, config, job, new ScanController.Listener() {
            @Override
            public void status(String line) {
                SwingUtilities.invokeLater(() -> {
                    status.setText(line);
                    ScanController c = controller;
                    if (c != null && c.ident() != null) connection.showIdent(c.ident());
                });
            }

            @Override
            public void progress(int done, int total) {
                SwingUtilities.invokeLater(() -> {
                    progress.setMaximum(total);
                    progress.setValue(done);
                    progress.setString(done + " / " + total + " steps saved");
                });
            }

            @Override
            public void warning(String line) {
                int n = warningCount.incrementAndGet();
                SwingUtilities.invokeLater(() -> warnings.setText(n + " warning(s), last: " + line));
            }

            @Override
            public void finished(ScanController.Outcome o, String message) {
                try {
                    link.close();
                } catch (IOException e) {
                    // the scan is on disk already
                }
                SwingUtilities.invokeLater(() -> {
                    repaint.stop();
                    texturePanel.repaint();
                    rangePanel.repaint();
                    status.setText(switch (o) {
                        case COMPLETE -> "✓ Scan " + message;
                        case CANCELLED -> "Scan " + message;
                        case FAILED -> "✗ " + message;
                    });
                    setIdle(true);
                    if (o == ScanController.Outcome.COMPLETE) onComplete.accept(job.folder());
                });
            }
        });
        repaint.start();
        controller.start();
    }

    private void closeIfIdle() {
        ScanController c = controller;
        if (c != null && c.outcome() == null) {
            status.setText("A scan is running: cancel it first (the steps received are kept)");
            return;
        }
        repaint.stop();
        dispose();
    }

    String statusText() { return status.getText(); }
}
