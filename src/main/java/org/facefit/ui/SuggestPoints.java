package org.facefit.ui;

import boofcv.struct.image.InterleavedU8;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.edit.EditController;

/**
 * Edit → Suggest points: every named texture point of the project placed from the current photo's
 * face landmarks (docs/landmarks-suggest.md), found in the background with progress and Cancel, then
 * applied as one undoable edit. Points whose names the map does not know stay where they are.
 */
final class SuggestPoints {
    private final MainWindow window;

    SuggestPoints(MainWindow window) {
        this.window = window;
    }

    JMenuItem item() {
        JMenuItem i = new JMenuItem("Suggest points");
        i.setName("edit.suggestPoints");
        i.setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_G, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK));
        i.addActionListener(e -> run());
        return i;
    }

    /** Starts the work; returns the task, or null when there is no photo or editor yet. */
    LongTask<List<SuggestedPoint>> run() {
        BufferedImage photo = window.photo();
        EditController c = window.editTools().controller();
        if (photo == null || c == null) {
            Dialogs.current().error(window, "Suggest points", "Open a photo first (File → Open texture…)");
            return null;
        }
        InterleavedU8 img = ImageFiles.fromBufferedImage(photo);
        return LongTask.of(window, "Suggesting points", pr -> {
            pr.update(0.2, "Loading the face models…");
            try (FaceModels models = FaceModels.load()) {
                pr.check();
                pr.update(0.6, "Finding the face…");
                LandmarkResult r = new PhotoLandmarker(models).landmarks(img);
                pr.check();
                if (!r.found()) throw new IllegalArgumentException("the photo: " + LandmarkResult.NO_FACE);
                return PointSuggester.embedded().suggest(r.require());
            }
        }).onSuccess(this::apply).onError(m -> Dialogs.current().error(window, "Suggest points", m)).start();
    }

    private void apply(List<SuggestedPoint> pts) {
        EditController c = window.editTools().controller();
        if (c == null) return;
        Map<String, SuggestedPoint> byName = new HashMap<>();
        for (SuggestedPoint p : pts) byName.put(p.name(), p);
        Map<Integer, TexturePoint> moves = new HashMap<>();
        for (Correspondence k : c.model().correspondences().all()) {
            SuggestedPoint p = k.name() == null ? null : byName.get(k.name());
            if (p != null) moves.put(k.id(), new TexturePoint(p.x(), p.y()));
        }
        int n = c.moveTexturePoints("Suggest points", moves);
        window.status().message(n + " texture points suggested — review them (Edit → Undo puts them back)");
    }
}
