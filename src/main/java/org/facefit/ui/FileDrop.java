package org.facefit.ui;

import java.awt.datatransfer.DataFlavor;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.TransferHandler;

/** Drop mesh files (.obj, .ply, .stl, .gltf, .glb) and images (.png, .jpg, .jpeg, .bmp) onto the window to open them. */
final class FileDrop extends TransferHandler {
    private final MainWindow window;

    FileDrop(MainWindow window) {
        this.window = window;
    }

    /** The GL canvas is heavyweight and needs a drop target of its own. */
    void installOn(java.awt.Component heavyweight) {
        new java.awt.dnd.DropTarget(heavyweight, java.awt.dnd.DnDConstants.ACTION_COPY, new java.awt.dnd.DropTargetAdapter() {
            @Override
            public void drop(java.awt.dnd.DropTargetDropEvent e) {
                e.acceptDrop(java.awt.dnd.DnDConstants.ACTION_COPY);
                boolean ok = importData(new TransferSupport(heavyweight, e.getTransferable()));
                e.dropComplete(ok);
            }
        }, true);
    }

    @Override
    public boolean canImport(TransferSupport s) {
        return s.isDataFlavorSupported(DataFlavor.javaFileListFlavor);
    }

    @Override
    public boolean importData(TransferSupport s) {
        if (!canImport(s)) return false;
        try {
            List<?> files = (List<?>) s.getTransferable().getTransferData(DataFlavor.javaFileListFlavor);
            List<Path> paths = new ArrayList<>();
            for (Object o : files) if (o instanceof File f) paths.add(f.toPath());
            window.open(paths);
            return true;
        } catch (java.awt.datatransfer.UnsupportedFlavorException | java.io.IOException e) {
            window.status().message("Drop failed: " + e.getMessage());
            return false;
        }
    }
}
