package org.facefit.ui;

import java.awt.datatransfer.DataFlavor;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.TransferHandler;
import java.awt.Component;
import java.awt.datatransfer.UnsupportedFlavorException;
import java.awt.dnd.DnDConstants;
import java.awt.dnd.DropTarget;
import java.awt.dnd.DropTargetAdapter;
import java.awt.dnd.DropTargetDropEvent;
import java.io.IOException;

/** Drop mesh files (.obj, .ply, .stl, .gltf, .glb) and images (.png, .jpg, .jpeg, .bmp) onto the window to open them. */
final class FileDrop extends TransferHandler {
    private final MainWindow window;

    FileDrop(MainWindow window) {
        this.window = window;
    }

    /** The GL canvas is heavyweight and needs a drop target of its own. */
    void installOn(Component heavyweight) {
        new DropTarget(heavyweight, DnDConstants.ACTION_COPY, new DropTargetAdapter() {
            @Override
            public void drop(DropTargetDropEvent e) {
                e.acceptDrop(DnDConstants.ACTION_COPY);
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
        } catch (UnsupportedFlavorException | IOException e) {
            window.status().message("Drop failed: " + e.getMessage());
            return false;
        }
    }
}
