package org.facefit.ui;

import java.awt.BorderLayout;
import java.awt.FlowLayout;
import javax.swing.BorderFactory;
import javax.swing.Box;
import javax.swing.JButton;
import javax.swing.BoxLayout;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JSeparator;
import javax.swing.SwingConstants;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Mesh;
import org.facefit.ui.doc.UserPrefs;
import java.awt.Dimension;

/** The strip under the view: mesh and texture in use, the GL renderer, progress and messages. */
final class StatusBar extends JPanel {
    private final JLabel mesh = new JLabel("no mesh");
    private final JLabel texture = new JLabel("no texture");
    private final JLabel gl = new JLabel("OpenGL: starting");
    private final JLabel message = new JLabel(" ");
    /**
     * "N warnings…" before the message (never clipped by a long one): opens the list of the last file's
     * warnings; shown only while the message is about them.
     */
    private final JButton details = new JButton();
    private final JProgressBar progress = new JProgressBar();
    private int busy;
    /** Every message shown, oldest first, with the time (at most {@link #LOG_SIZE}). */
    private final java.util.ArrayDeque<String> log = new java.util.ArrayDeque<>();
    static final int LOG_SIZE = 500;
    private static final java.time.format.DateTimeFormatter TIME = java.time.format.DateTimeFormatter.ofPattern("HH:mm:ss");

    StatusBar() {
        // What is shown and the messages on the left (clipped when the window is narrow); progress and
        // the GL renderer always visible on the right.
        super(new BorderLayout());
        setBorder(BorderFactory.createEmptyBorder(3, 8, 3, 8));
        progress.setIndeterminate(true);
        progress.setVisible(false);
        progress.setPreferredSize(new Dimension(120, 14));
        JPanel left = new JPanel();
        left.setOpaque(false);
        left.setLayout(new BoxLayout(left, BoxLayout.X_AXIS));
        left.add(mesh);
        left.add(separator());
        left.add(texture);
        left.add(separator());
        left.add(details);
        left.add(message);
        left.setMinimumSize(new Dimension(0, 0));
        JPanel right = new JPanel();
        right.setOpaque(false);
        right.setLayout(new BoxLayout(right, BoxLayout.X_AXIS));
        right.add(Box.createHorizontalStrut(8));
        right.add(progress);
        right.add(Box.createHorizontalStrut(8));
        right.add(gl);
        add(left, BorderLayout.CENTER);
        add(right, BorderLayout.EAST);
        mesh.setName("status.mesh");
        texture.setName("status.texture");
        message.setName("status.message");
        gl.setName("status.gl");
        details.setName("status.details");
        details.putClientProperty("JButton.buttonType", "borderless");
        details.setToolTipText("List every warning of the file (file and line), with Copy");
        details.setVisible(false);
    }

    private static JPanel separator() {
        JPanel p = new JPanel(new FlowLayout(FlowLayout.CENTER, 6, 0));
        p.setOpaque(false);
        JSeparator s = new JSeparator(SwingConstants.VERTICAL);
        s.setPreferredSize(new Dimension(2, 14));
        p.add(s);
        p.setMaximumSize(p.getPreferredSize());
        return p;
    }

    void showMesh(String name, Mesh m) {
        mesh.setText(String.format("%s — %,d vertices, %,d triangles", name, m.vertexCount(), m.triangleCount()));
        UserPrefs.Units u = UserPrefs.units();
        Bounds b = Bounds.of(m);
        double k = u.millimetres();
        mesh.setToolTipText(b.isEmpty() ? mesh.getText() : String.format(java.util.Locale.ROOT,
                "<html>%s<br>size %.0f × %.0f × %.0f mm (mesh in %s: File → Preferences…)</html>", escape(mesh.getText()),
                (b.maxX() - b.minX()) * k, (b.maxY() - b.minY()) * k, (b.maxZ() - b.minZ()) * k, u.symbol()));
    }

    void showTexture(String name, int width, int height) {
        texture.setText(String.format("%s — %d × %d", name, width, height));
        texture.setToolTipText("The photo: " + texture.getText());
    }

    void showGl(String renderer) {
        // "llvmpipe (LLVM 15.0.6, 256 bits) (OpenGL 4.5 (Core Profile) Mesa 22.3.6)" → "llvmpipe"
        int cut = renderer.indexOf(" (");
        gl.setText(cut > 0 ? renderer.substring(0, cut) : renderer);
        gl.setToolTipText(renderer);
    }

    /** Shows a message; its tooltip is the whole text (the label clips a long one) and it joins the {@link #log()}. */
    void message(String text) {
        message.setText(text == null || text.isEmpty() ? " " : text);
        message.setToolTipText(text == null || text.isBlank() ? null : "<html><p width=600>" + escape(text)
                + "</p><br><i>Click: every message of this session</i></html>");
        if (text != null && !text.isBlank()) {
            log.addLast(java.time.LocalTime.now().format(TIME) + "  " + text);
            while (log.size() > LOG_SIZE) log.removeFirst();
        }
        details.setVisible(false);
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    /** The messages of this session, oldest first, each with its time. */
    java.util.List<String> log() { return java.util.List.copyOf(log); }

    /** A click on the message runs {@code open} (the window shows the {@link #log()}). */
    void onMessageClick(Runnable open) {
        message.addMouseListener(new java.awt.event.MouseAdapter() {
            @Override
            public void mouseClicked(java.awt.event.MouseEvent e) {
                open.run();
            }
        });
    }

    /** A message about a file read with {@code count} warnings: the "N warnings…" button before it runs {@code open}. */
    void messageWithDetails(String text, int count, Runnable open) {
        message(text);
        details.setText(count == 1 ? "1 warning…" : count + " warnings…");
        for (var l : details.getActionListeners()) details.removeActionListener(l);
        details.addActionListener(e -> open.run());
        details.setVisible(true);
        revalidate();
    }

    /** Shows a running task; calls nest. */
    void startBusy(String what) {
        busy++;
        progress.setVisible(true);
        message(what);
        revalidate();
    }

    void endBusy() {
        busy = Math.max(0, busy - 1);
        progress.setVisible(busy > 0);
        revalidate();
    }

    String meshText() { return mesh.getText(); }
    String textureText() { return texture.getText(); }
    String messageText() { return message.getText(); }
    /** Whether a task is shown as running (the progress bar). */
    boolean isBusy() { return busy > 0; }
    JButton detailsButton() { return details; }
}
