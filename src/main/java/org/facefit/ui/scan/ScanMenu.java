package org.facefit.ui.scan;

import java.awt.Component;
import java.awt.Window;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.project.Project;
import org.facefit.scanner.PointCloudFiles;
import org.facefit.scanner.ScanImport;
import org.facefit.ui.doc.Errors;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;

/**
 * Scan: Connect…, Scan…, Resume or discard a partial scan…, Import scan files…, Fit head to scan…
 * (docs/ui-doc.md, docs/scanner.md).
 */
public final class ScanMenu {
    /** What the menu needs from the window. */
    public interface Host {
        ProjectDocument document();

        /** Shows the project's mesh and texture again (after the fit or its undo). */
        void showProject(Project p);

        void status(String message);

        /** The texture points do not fit the new texture: take the operator to re-place them (the Point set tool), saying why. */
        default void replacePoints(String why) { status(why); }
    }

    private final Component owner;
    private final Host host;
    private final JMenu menu = new JMenu("Scan");
    private Path lastScan;

    public ScanMenu(Component owner, Host host) {
        this.owner = owner;
        this.host = host;
        menu.setMnemonic(KeyEvent.VK_C);
        menu.add(item("Connect…", "scanmenu.connect", this::connect));
        menu.add(item("Scan…", "scanmenu.scan", () -> openScanDialog(null)));
        menu.add(item("Resume or discard a partial scan…", "scanmenu.resume", this::resumePartial));
        menu.addSeparator();
        menu.add(item("Import scan files…", "scanmenu.import", this::importFiles));
        menu.add(item("Fit head to scan…", "scanmenu.fit", this::fit));
    }

    public JMenu menu() { return menu; }

    private static JMenuItem item(String text, String name, Runnable r) {
        JMenuItem i = new JMenuItem(text);
        i.setName(name);
        i.addActionListener(e -> r.run());
        return i;
    }

    private Window window() {
        return owner instanceof Window w ? w : SwingUtilities.getWindowAncestor(owner);
    }

    /** Port, baud, framing and Identify; OK remembers them for Scan…. */
    void connect() {
        ConnectionPanel p = new ConnectionPanel();
        int r = JOptionPane.showConfirmDialog(owner, p, "Connect to the scanner", JOptionPane.OK_CANCEL_OPTION, JOptionPane.PLAIN_MESSAGE);
        if (r == JOptionPane.OK_OPTION) {
            try {
                p.settings();
                p.remember();
                host.status("Scanner: " + p.portName()
                        + (p.identText().startsWith("✗") || p.identText().startsWith("not") ? "" : " — " + p.identText()));
            } catch (IllegalArgumentException e) {
                Errors.show(owner, "Connect to the scanner", e.getMessage());
            }
        }
    }

    /** Opens the Scan dialog (on {@code folder} if given). */
    public ScanDialog openScanDialog(Path folder) {
        ScanDialog d = new ScanDialog(window());
        if (folder != null) d.setFolder(folder);
        d.onComplete(p -> {
            lastScan = p;
            host.status("Scan complete in " + p + " — Scan → Fit head to scan… next");
        });
        d.setVisible(true);
        return d;
    }

    private Path chooseFolder(String title) {
        JFileChooser fc = new JFileChooser(lastScan != null ? lastScan.getParent().toFile() : null);
        fc.setDialogTitle(title);
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        return fc.showDialog(owner, "Choose") == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
    }

    private void resumePartial() {
        Path f = chooseFolder("Folder with a partial scan");
        if (f != null) openScanDialog(f);
    }

    private void importFiles() {
        JFileChooser tex = new JFileChooser();
        tex.setDialogTitle("Import scan: the cylindrical texture");
        tex.setFileFilter(new FileNameExtensionFilter("Images (.png, .jpg, .jpeg, .bmp)", "png", "jpg", "jpeg", "bmp"));
        if (tex.showOpenDialog(owner) != JFileChooser.APPROVE_OPTION) return;
        JFileChooser pts = new JFileChooser(tex.getCurrentDirectory());
        pts.setDialogTitle("Import scan: the point cloud");
        pts.setFileFilter(new FileNameExtensionFilter("Point clouds (.ply, .obj)", "ply", "obj"));
        if (pts.showOpenDialog(owner) != JFileChooser.APPROVE_OPTION) return;
        String unit = JOptionPane.showInputDialog(owner, "Millimetres per unit of the point cloud (1 = mm, 10 = cm):", "1");
        if (unit == null) return;
        double unitMm;
        try {
            unitMm = Double.parseDouble(unit.trim());
            if (!(unitMm > 0)) throw new NumberFormatException();
        } catch (NumberFormatException e) {
            Errors.show(owner, "Import scan files", "\"" + unit + "\" is not a positive number of millimetres");
            return;
        }
        Path out = chooseFolder("Import scan: the new scan folder");
        if (out == null) return;
        Path texture = tex.getSelectedFile().toPath(), cloud = pts.getSelectedFile().toPath();
        LongTask.<Path>of(owner, "Importing the scan", p -> {
            p.update(-1, "Reading " + texture.getFileName() + "…");
            InterleavedU8 img = ImageFiles.read(texture);
            p.check();
            p.update(-1, "Reading " + cloud.getFileName() + "…");
            double[] xyz = PointCloudFiles.read(cloud);
            p.check();
            ScanImport.write(img, xyz, unitMm, 0.5, out);
            return out;
        }).onSuccess(dir -> {
            lastScan = dir;
            host.status("Imported into " + dir + " — Scan → Fit head to scan… next");
        }).start();
    }

    /**
     * Fit head to scan: one window with the folder (the last scan by default), the option, the result and a
     * preview of the texture points on face.png ({@link ScanFitDialog}); Apply applies it as one undoable
     * edit and says in the status bar what happened to the points; when they could not be placed, the
     * editor is taken to re-place them ({@link Host#replacePoints}).
     */
    void fit() {
        ScanFitDialog d = new ScanFitDialog(owner, lastScan, host.document().project(), o -> {
            try {
                ProjectDocument doc = host.document();
                ScanFit.apply(o, doc, () -> host.showProject(doc.project()));
                boolean points = !doc.project().correspondences().isEmpty();
                boolean placed = o.texturePoints() != null;
                host.status(String.format("Fitted: rms %.2f mm; %s (Edit → Undo reverts)", o.result().residuals().rms(),
                        o.texturePointsNote()));
                if (points && !placed && o.faceTexture() != null) host.replacePoints(o.texturePointsNote());
            } catch (IOException e) {
                Errors.show(owner, "Fit head to scan", Errors.describe(e));
            }
        });
        d.setVisible(true);
    }
}
