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
import org.facefit.ui.doc.ProjectFolder;

/**
 * File → Export…: the head as glTF 2.0 (.glb, texture embedded), PLY (+ PNG) or a textured OBJ (+ MTL +
 * PNG) ({@link HeadExport}), or a PNG screenshot of the view. The chooser opens in the project's folder.
 */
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
        JFileChooser fc = new JFileChooser(ProjectFolder.of(window.document()).toFile());
        fc.setDialogTitle("Export");
        java.util.Map<javax.swing.filechooser.FileFilter, HeadExport.Format> formats = new java.util.LinkedHashMap<>();
        for (HeadExport.Format f : HeadExport.Format.values()) {
            FileNameExtensionFilter filter = new FileNameExtensionFilter(f.description, f.extension);
            formats.put(filter, f);
            fc.addChoosableFileFilter(filter);
        }
        FileNameExtensionFilter shot = new FileNameExtensionFilter("Screenshot of the view (.png)", "png");
        fc.addChoosableFileFilter(shot);
        fc.setAcceptAllFileFilterUsed(false);
        fc.setFileFilter(formats.keySet().iterator().next());
        fc.setSelectedFile(new File("head.glb"));
        fc.addPropertyChangeListener(JFileChooser.FILE_FILTER_CHANGED_PROPERTY, e -> {
            HeadExport.Format f = formats.get(fc.getFileFilter());
            fc.setSelectedFile(new File("head." + (f == null ? "png" : f.extension)));
        });
        ToolTips.forChooser(fc, "What to write: glTF (.glb, texture inside), PLY, textured OBJ, or a screenshot of the view",
                "The folder to export into");
        if (fc.showSaveDialog(window) != JFileChooser.APPROVE_OPTION) return;
        Path target = fc.getSelectedFile().toPath();
        if (fc.getFileFilter() == shot) screenshot(withExtension(target, "png"));
        else {
            HeadExport.Format f = formats.get(fc.getFileFilter());
            export(withExtension(target, f.extension), f);
        }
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

    /** Writes the shown head in the background; the status bar says what was written, a dialog what failed. */
    SwingWorker<Path[], Void> export(Path obj, HeadExport.Format format) {
        Mesh mesh = window.view().drawnMesh();
        BufferedImage tex = window.view().texture();
        window.status().startBusy("Exporting " + obj.getFileName() + "…");
        SwingWorker<Path[], Void> w = new SwingWorker<>() {
            @Override
            protected Path[] doInBackground() throws Exception {
                return HeadExport.write(mesh, tex, obj, format);
            }

            @Override
            protected void done() {
                window.status().endBusy();
                try {
                    Path[] files = get();
                    window.status().message(files.length == 1 ? "Exported " + obj : "Exported " + files.length + " files: " + obj
                            + " and beside it " + java.util.Arrays.stream(files).skip(1).map(p -> p.getFileName().toString())
                            .collect(java.util.stream.Collectors.joining(", ")));
                } catch (ExecutionException e) {
                    window.showError("Export failed", FileReaders.describe(obj, e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        w.execute();
        return w;
    }
}
