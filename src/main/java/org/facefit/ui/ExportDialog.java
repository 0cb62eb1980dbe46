package org.facefit.ui;

import org.facefit.image.io.ImageFiles;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import javax.swing.JFileChooser;
import javax.swing.SwingWorker;
import javax.swing.filechooser.FileNameExtensionFilter;
import java.io.IOException;
import java.util.concurrent.ExecutionException;
import org.facefit.mesh.Mesh;

/** File → Export…: a textured OBJ (+ MTL + PNG) of the head, or a PNG screenshot of the view. */
final class ExportDialog {
    private final MainWindow window;

    ExportDialog(MainWindow window) {
        this.window = window;
    }

    void show() {
        if (window.view().mesh() == null) {
            window.showError("Export", "Nothing to export: open a mesh first.");
            return;
        }
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle("Export");
        FileNameExtensionFilter obj = new FileNameExtensionFilter("Textured OBJ (.obj + .mtl + .png)", "obj");
        FileNameExtensionFilter shot = new FileNameExtensionFilter("Screenshot of the view (.png)", "png");
        fc.addChoosableFileFilter(obj);
        fc.addChoosableFileFilter(shot);
        fc.setAcceptAllFileFilterUsed(false);
        fc.setFileFilter(obj);
        fc.setSelectedFile(new File("head.obj"));
        if (fc.showSaveDialog(window) != JFileChooser.APPROVE_OPTION) return;
        Path target = fc.getSelectedFile().toPath();
        if (fc.getFileFilter() == shot) screenshot(withExtension(target, "png"));
        else texturedObj(withExtension(target, "obj"));
    }

    private static Path withExtension(Path p, String ext) {
        return FileKinds.extension(p).equals(ext) ? p : p.resolveSibling(p.getFileName() + "." + ext);
    }

    /** Renders the view into an image (on the event thread, where the GL context lives) and saves it. */
    void screenshot(Path png) {
        try {
            BufferedImage img = window.view().snapshot();
            ImageFiles.writePng(ImageFiles.fromBufferedImage(img), png);
            window.status().message("Saved screenshot " + png);
        } catch (Exception e) {
            window.showError("Export failed", FileReaders.describe(png, e));
        }
    }

    void texturedObj(Path obj) {
        Mesh mesh = window.view().mesh();
        BufferedImage tex = window.view().texture();
        window.status().startBusy("Exporting " + obj.getFileName() + "…");
        new SwingWorker<Path[], Void>() {
            @Override
            protected Path[] doInBackground() throws Exception {
                return TexturedObjExport.write(mesh, tex, obj);
            }

            @Override
            protected void done() {
                window.status().endBusy();
                try {
                    window.status().message("Exported " + get().length + " files next to " + obj);
                } catch (ExecutionException e) {
                    window.showError("Export failed", FileReaders.describe(obj, e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }
}
