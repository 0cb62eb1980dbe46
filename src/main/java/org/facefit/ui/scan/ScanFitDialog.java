package org.facefit.ui.scan;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.FlowLayout;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.function.Consumer;
import javax.swing.BorderFactory;
import javax.swing.ImageIcon;
import javax.swing.JButton;
import javax.swing.JCheckBox;
import javax.swing.JDialog;
import javax.swing.JFileChooser;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JTextArea;
import javax.swing.JTextField;
import javax.swing.SwingUtilities;
import org.facefit.correspond.TexturePoint;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.ui.doc.LongTask;

/**
 * Fit head to scan in one window: the scan folder, the anisotropic option, Fit, then the result — the
 * residuals, what happens to the texture points, and a preview of face.png with the points where the fit
 * puts them — and Apply or Close. The fit runs in the background ({@link ScanFit#compute}); its failure is
 * stated in the window. {@code apply} receives the outcome on Apply.
 */
final class ScanFitDialog extends JDialog {
    /** The preview shows face.png at this many screen pixels per pixel (it is small: 151 × 246 at 360 steps). */
    static final int PREVIEW_ZOOM = 2;
    private final JTextField folder = new JTextField(32);
    private final JCheckBox aniso = new JCheckBox("Also scale width, height and depth separately (anisotropic)", true);
    private final JButton fit = new JButton("Fit"), apply = new JButton("Apply to the project"), close = new JButton("Close");
    private final JTextArea result = new JTextArea(5, 50);
    private final JLabel preview = new JLabel("", JLabel.CENTER);
    private final Project project;
    private final Consumer<ScanFit.Outcome> onApply;
    private ScanFit.Outcome outcome;

    ScanFitDialog(Component owner, Path scanDir, Project project, Consumer<ScanFit.Outcome> onApply) {
        super(owner instanceof Window w ? w : SwingUtilities.getWindowAncestor(owner), "Fit head to scan", ModalityType.MODELESS);
        this.project = project;
        this.onApply = onApply;
        setName("scan.fitDialog");
        org.facefit.ui.doc.EscapeCloses.install(this);
        folder.setText(scanDir == null ? "" : scanDir.toString());
        JButton choose = new JButton("Choose…");
        choose.addActionListener(e -> choose());
        choose.setToolTipText("Choose a scan folder (with face.png and the range data)");
        aniso.setToolTipText("Besides one overall scale, fit the head's width, height and depth to the scan separately");
        fit.setToolTipText("Fit the generic head to the scan (landmarks, then ICP) in the background; the project is unchanged");
        apply.setToolTipText("Make the fitted head and the scan's texture the project's (one undoable edit)");
        close.setToolTipText("Close without changing the project (Esc)");
        JPanel top = new JPanel(new BorderLayout(4, 4));
        JPanel row = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        row.add(new JLabel("Scan folder"));
        row.add(folder);
        row.add(choose);
        top.add(row, BorderLayout.NORTH);
        JPanel opts = new JPanel(new FlowLayout(FlowLayout.LEFT, 4, 2));
        opts.add(aniso);
        opts.add(fit);
        top.add(opts, BorderLayout.SOUTH);
        result.setEditable(false);
        result.setLineWrap(true);
        result.setWrapStyleWord(true);
        result.setText("Choose the scan folder and press Fit. The texture points are placed on the scan's face.png by the same fit.");
        result.setBorder(BorderFactory.createEmptyBorder(4, 4, 4, 4));
        JPanel centre = new JPanel(new BorderLayout());
        centre.add(result, BorderLayout.NORTH);
        centre.add(preview, BorderLayout.CENTER);
        JPanel buttons = new JPanel(new FlowLayout(FlowLayout.RIGHT));
        buttons.add(apply);
        buttons.add(close);
        apply.setEnabled(false);
        fit.addActionListener(e -> runFit());
        apply.addActionListener(e -> {
            ScanFit.Outcome o = outcome;
            dispose();
            if (o != null) onApply.accept(o);
        });
        close.addActionListener(e -> dispose());
        JPanel content = new JPanel(new BorderLayout(6, 6));
        content.setBorder(BorderFactory.createEmptyBorder(8, 8, 8, 8));
        content.add(top, BorderLayout.NORTH);
        content.add(centre, BorderLayout.CENTER);
        content.add(buttons, BorderLayout.SOUTH);
        setContentPane(content);
        getRootPane().setDefaultButton(fit);
        pack();
        setLocationRelativeTo(owner);
    }

    private void choose() {
        JFileChooser fc = new JFileChooser(folder.getText().isBlank() ? null : Path.of(folder.getText()).toFile());
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        fc.setDialogTitle("Fit head to scan: the scan folder");
        if (fc.showDialog(this, "Choose") == JFileChooser.APPROVE_OPTION) folder.setText(fc.getSelectedFile().toString());
    }

    private void runFit() {
        if (folder.getText().isBlank()) {
            result.setText("Choose the scan folder first.");
            return;
        }
        Path dir = Path.of(folder.getText().trim());
        boolean a = aniso.isSelected();
        outcome = null;
        apply.setEnabled(false);
        fit.setEnabled(false);
        result.setText("Fitting the head to the scan in " + dir + "…");
        preview.setIcon(null);
        LongTask.<ScanFit.Outcome>of(this, "Fitting the head to the scan", p -> ScanFit.compute(project, dir, a, p))
                .onSuccess(this::show)
                .onError(msg -> result.setText("The fit failed: " + msg))
                .onEnd(o -> fit.setEnabled(true))
                .start();
    }

    private void show(ScanFit.Outcome o) {
        outcome = o;
        result.setText(o.summary() + "\nTexture: " + (o.faceTexture() == null ? "unchanged (no face.png)" : o.faceTexture().getFileName())
                + "; " + o.texturePointsNote() + ".");
        apply.setEnabled(true);
        getRootPane().setDefaultButton(apply);
        preview.setIcon(o.faceTexture() == null ? null : new ImageIcon(previewImage(o)));
        pack();
    }

    private static BufferedImage previewImage(ScanFit.Outcome o) {
        BufferedImage face;
        try {
            face = ImageFiles.toBufferedImage(ImageFiles.read(o.faceTexture()));
        } catch (IOException e) {
            return new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB);
        }
        int k = PREVIEW_ZOOM;
        BufferedImage out = new BufferedImage(face.getWidth() * k, face.getHeight() * k, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(face, 0, 0, out.getWidth(), out.getHeight(), null);
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        if (o.texturePoints() != null) {
            for (TexturePoint p : o.texturePoints().values()) {
                g.setColor(Color.BLACK);
                g.fillOval((int) Math.round(p.x() * k) - 3, (int) Math.round(p.y() * k) - 3, 6, 6);
                g.setColor(Color.YELLOW);
                g.fillOval((int) Math.round(p.x() * k) - 2, (int) Math.round(p.y() * k) - 2, 4, 4);
            }
        }
        g.dispose();
        return out;
    }

    /** The result text (tests). */
    String resultText() { return result.getText(); }
}
