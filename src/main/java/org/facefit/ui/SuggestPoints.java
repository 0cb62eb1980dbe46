package org.facefit.ui;

import boofcv.struct.image.InterleavedU8;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.swing.JMenuItem;
import javax.swing.JOptionPane;
import javax.swing.KeyStroke;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.project.Project;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.edit.EditController;
import org.facefit.ui.edit.SuggestionMarks;

/**
 * Edit → Suggest points: every named texture point of the project placed from the current photo's
 * face landmarks (docs/landmarks-suggest.md), found in the background with progress and Cancel, then
 * applied as one undoable edit. Points whose names the map does not know stay where they are. When
 * the operator has corrected suggested points ({@link SuggestionMarks}), a question first: keep them
 * (the default) or replace every point. The window's marks live here, outliving the editing sessions;
 * opening another project or showing another photo clears them, New from photo… marks every point.
 */
final class SuggestPoints {
    /** The choices when corrected points exist, in the order of the dialog's buttons. */
    static final String[] CHOICES = {"Keep my corrected points", "Replace all", "Cancel"};
    static final int KEEP = 0, REPLACE_ALL = 1;

    private final MainWindow window;
    private final SuggestionMarks marks = new SuggestionMarks();
    /** New from photo… marked its points before its photo is shown. */
    private boolean keepForNextPhoto;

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

    /** The marks of the window's points (tests read them). */
    SuggestionMarks marks() { return marks; }

    /** A new editing session started: it draws these marks. */
    void attach() {
        EditController c = window.editTools().controller();
        if (c != null) c.setSuggestions(marks);
    }

    /** Another project opened (new, open, restore): nothing is suggested in it. */
    void listenTo(ProjectDocument doc) {
        doc.addListener((d, change) -> {
            if (change == ProjectDocument.Change.REPLACED) marks.clear();
        });
    }

    /** Every point of {@code p} (File → New from photo…) suggested, until the operator touches it; its photo comes next. */
    void markAll(Project p) {
        marks.markAll(p.correspondences().all());
        keepForNextPhoto = true;
    }

    /** Another photo is shown: the points were suggested on the previous one (except the photo of New from photo…). */
    void photoChanged() {
        if (!keepForNextPhoto) marks.clear();
        keepForNextPhoto = false;
    }

    /** Starts the work; returns the task, or null when there is no photo or editor yet, or the question was cancelled. */
    LongTask<List<SuggestedPoint>> run() {
        BufferedImage photo = window.photo();
        EditController c = window.editTools().controller();
        if (photo == null || c == null) {
            Dialogs.current().error(window, "Suggest points", "Open a photo first (File → Open texture…)");
            return null;
        }
        int corrected = c.suggestions().correctedCount(c.model().correspondences().all());
        int choice = REPLACE_ALL;
        if (corrected > 0) {
            String q = corrected + (corrected == 1 ? " point was" : " points were") + " corrected since they were suggested."
                    + " Keep them and suggest the others, or replace every point?";
            choice = Dialogs.current().choose(window, "Suggest points", q, CHOICES, KEEP, JOptionPane.QUESTION_MESSAGE);
            if (choice != KEEP && choice != REPLACE_ALL) return null;
        }
        boolean keep = choice == KEEP;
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
        }).onSuccess(pts -> apply(pts, keep)).onError(m -> Dialogs.current().error(window, "Suggest points", m)).start();
    }

    private void apply(List<SuggestedPoint> pts, boolean keepCorrected) {
        EditController c = window.editTools().controller();
        if (c == null) return;
        Map<String, SuggestedPoint> byName = new HashMap<>();
        for (SuggestedPoint p : pts) byName.put(p.name(), p);
        Map<Integer, TexturePoint> moves = new HashMap<>();
        int kept = 0;
        for (Correspondence k : c.model().correspondences().all()) {
            SuggestedPoint p = k.name() == null ? null : byName.get(k.name());
            if (p == null) continue;
            if (keepCorrected && c.suggestions().isCorrected(k)) {
                kept++;
                continue;
            }
            moves.put(k.id(), new TexturePoint(p.x(), p.y()));
        }
        int n = c.suggestTexturePoints("Suggest points", moves);
        window.status().message(n + " texture points suggested" + (kept > 0 ? ", " + kept + " corrected points kept" : "")
                + " — review them (dashed rings; Edit → Undo puts them back)");
    }
}
