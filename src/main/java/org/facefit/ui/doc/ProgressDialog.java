package org.facefit.ui.doc;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Dialog;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.GraphicsEnvironment;
import java.awt.Window;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JDialog;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.SwingUtilities;
import javax.swing.Timer;

/**
 * A small window with a progress bar and Cancel for work that lasts more than a moment: it appears
 * only after {@code delayMs}, so short work never flashes a window. Event thread only; nothing is
 * shown when headless.
 */
public final class ProgressDialog {
    private final Component owner;
    private final String title;
    private final Runnable onCancel;
    private final JProgressBar bar = new JProgressBar(0, 1000);
    private final JLabel stage = new JLabel(" ");
    private final Timer timer;
    private JDialog dialog;
    private boolean closed;

    private ProgressDialog(Component owner, String title, int delayMs, Runnable onCancel) {
        this.owner = owner;
        this.title = title;
        this.onCancel = onCancel;
        bar.setIndeterminate(true);
        timer = new Timer(Math.max(0, delayMs), e -> show());
        timer.setRepeats(false);
    }

    /** Schedules the window to appear after {@code delayMs} (negative: never); Cancel calls {@code onCancel}. */
    public static ProgressDialog after(Component owner, String title, int delayMs, Runnable onCancel) {
        ProgressDialog d = new ProgressDialog(owner, title, delayMs, onCancel);
        if (delayMs >= 0 && !GraphicsEnvironment.isHeadless()) d.timer.start();
        return d;
    }

    /** Progress in [0, 1] (negative: indeterminate) and the stage, or null to keep it. */
    public void update(double fraction, String text) {
        if (fraction < 0) bar.setIndeterminate(true);
        else {
            bar.setIndeterminate(false);
            bar.setValue((int) Math.round(1000 * Math.min(1, fraction)));
        }
        if (text != null) stage.setText(text);
    }

    /** The work ended: the window goes (or never comes). */
    public void close() {
        closed = true;
        timer.stop();
        if (dialog != null) dialog.dispose();
    }

    /** The window, once shown (tests). */
    public JDialog dialog() { return dialog; }

    private void show() {
        if (closed) return;
        Window w = owner instanceof Window ow ? ow : owner == null ? null : SwingUtilities.getWindowAncestor(owner);
        dialog = new JDialog(w, title, Dialog.ModalityType.MODELESS);
        JPanel p = new JPanel(new BorderLayout(8, 8));
        p.setBorder(BorderFactory.createEmptyBorder(12, 12, 12, 12));
        if (" ".equals(stage.getText())) stage.setText(title + "…");
        p.add(stage, BorderLayout.NORTH);
        bar.setPreferredSize(new Dimension(320, 16));
        p.add(bar, BorderLayout.CENTER);
        JButton cancel = new JButton("Cancel");
        cancel.setName("progress.cancel");
        cancel.setToolTipText("Stop this task; nothing it would have changed is changed");
        cancel.addActionListener(e -> {
            cancel.setEnabled(false);
            stage.setText("Cancelling…");
            onCancel.run();
        });
        JPanel south = new JPanel(new FlowLayout(FlowLayout.RIGHT, 0, 0));
        south.add(cancel);
        p.add(south, BorderLayout.SOUTH);
        dialog.setContentPane(p);
        dialog.setDefaultCloseOperation(JDialog.DO_NOTHING_ON_CLOSE);
        dialog.pack();
        dialog.setLocationRelativeTo(w);
        dialog.setVisible(true);
    }
}
