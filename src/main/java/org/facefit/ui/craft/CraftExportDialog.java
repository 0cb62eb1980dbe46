package org.facefit.ui.craft;

import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.SwingWorker;
import javax.swing.filechooser.FileFilter;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.facefit.mesh.Mesh;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.doc.ProjectFolder;

/** Craft → Export crafted face…: a save chooser (glb, ply, obj) in the project's folder, then {@link CraftExport} in the background. */
final class CraftExportDialog {
    private CraftExportDialog() {
    }

    static void show(JFrame owner, ProjectDocument doc, Mesh face, Mesh uvSource, BufferedImage texture, Consumer<String> status) {
        JFileChooser fc = new JFileChooser(ProjectFolder.of(doc).toFile());
        fc.setDialogTitle("Export crafted face");
        Map<FileFilter, String> formats = new LinkedHashMap<>();
        formats.put(new FileNameExtensionFilter("glTF 2.0 binary (.glb)", "glb"), "glb");
        formats.put(new FileNameExtensionFilter("PLY (.ply)", "ply"), "ply");
        formats.put(new FileNameExtensionFilter("OBJ with its material (.obj + .mtl)", "obj"), "obj");
        for (FileFilter f : formats.keySet()) fc.addChoosableFileFilter(f);
        fc.setAcceptAllFileFilterUsed(false);
        fc.setFileFilter(formats.keySet().iterator().next());
        fc.setSelectedFile(new File("crafted-face.glb"));
        fc.addPropertyChangeListener(JFileChooser.FILE_FILTER_CHANGED_PROPERTY, e -> {
            String ext = formats.get(fc.getFileFilter());
            if (ext != null) fc.setSelectedFile(new File("crafted-face." + ext));
        });
        if (fc.showSaveDialog(owner) != JFileChooser.APPROVE_OPTION) return;
        String ext = formats.get(fc.getFileFilter());
        Path target = fc.getSelectedFile().toPath();
        if (!target.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith("." + ext)) {
            target = target.resolveSibling(target.getFileName() + "." + ext);
        }
        export(owner, face.copy(), uvSource == null ? null : uvSource.copy(), texture, target, status);
    }

    /** Writes a copy of the face in the background; the status line says what was written, a dialog what failed. */
    static SwingWorker<Path[], Void> export(JFrame owner, Mesh face, Mesh uvSource, BufferedImage texture, Path target,
            Consumer<String> status) {
        status.accept("Exporting " + target.getFileName() + "…");
        SwingWorker<Path[], Void> w = new SwingWorker<>() {
            @Override
            protected Path[] doInBackground() throws Exception {
                return CraftExport.write(face, uvSource, texture, target);
            }

            @Override
            protected void done() {
                try {
                    Path[] files = get();
                    String beside = files.length > 1 ? " (+" + (files.length - 1) + " beside it)" : "";
                    status.accept("Exported the crafted face: " + target + beside);
                } catch (ExecutionException e) {
                    String msg = target + ": " + e.getCause().getMessage();
                    if (!Dialogs.current().error(owner, "Export failed", msg)) status.accept(msg);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        w.execute();
        return w;
    }
}
