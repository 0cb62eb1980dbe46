package org.facefit.ui;

import java.awt.image.BufferedImage;
import javax.swing.SwingWorker;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.facefit.texture.RestOfHeadFill;
import org.facefit.ui.view.StartupTiming;

/**
 * At start: marks when the editor's mapping of the default project is ready ({@code facefit.timing}),
 * and, when {@link StartMapCache} had no entry, stores this mapping for the next start — the UVs on
 * the event thread, the rendering texture ({@link RestOfHeadFill}, as the view shows it) on a
 * background thread. Only an unedited default project on the embedded head is stored.
 */
final class StartMapWriter {
    private StartMapWriter() {
    }

    /** How long after the mapping is ready the preferences are written in the background, ms. */
    static final int PREFERENCES_FLUSH_MS = 2000;

    /**
     * Writes the preferences the window stored while it settled (the workbench split's share) on a
     * background thread soon after the mapping is ready, so that the quit has nothing to write: at load 20
     * on two cores that write took 0.6–0.85 s of the quit.
     */
    private static void flushPreferencesSoon() {
        javax.swing.Timer t = new javax.swing.Timer(PREFERENCES_FLUSH_MS, e -> {
            Thread w = new Thread(() -> {
                try {
                    java.util.prefs.Preferences.userRoot().flush();
                    StartupTiming.mark("preferences written after the start");
                } catch (java.util.prefs.BackingStoreException | RuntimeException ex) {
                    // the quit writes them
                }
            }, "facefit-preferences");
            w.setDaemon(true);
            w.start();
        });
        t.setRepeats(false);
        t.start();
    }

    /**
     * {@code store}: write the cache once mapped; {@code untextured}: the view was given no texture (no mapping
     * of the photo at start), so the photo is handed to it once a session has mapped it.
     */
    static void whenMapped(MainWindow w, BufferedImage photo, boolean store, boolean untextured) {
        SwingWorker<?, ?> starting = w.editTools().starting();
        if (starting == null) {
            w.view().setStartFrames(false);
            return;
        }
        starting.addPropertyChangeListener(e -> {
            if (!"state".equals(e.getPropertyName()) || e.getNewValue() != SwingWorker.StateValue.DONE) return;
            w.view().setStartFrames(false);
            if (starting.isCancelled()) return;
            StartupTiming.mark("mapping ready");
            flushPreferencesSoon();
            MappingSession s = w.document().mappingSession();
            // The rendering texture may come later (RenderingTexture); until then the photo on the mapped UVs.
            if (untextured && s != null && w.photo() == photo && w.headView().texture() == null && !w.headView().showsPainting()) {
                w.headView().headTexture(photo);
            }
            if (!store || s == null || w.document().isDirty() || !s.isSettled()
                    || !Project.EMBEDDED_HEAD.equals(s.project().meshSource())
                    || !Project.EMBEDDED_PORTRAIT.equals(s.project().textureSource())
                    || photo.getWidth() != s.textureWidth() || photo.getHeight() != s.textureHeight()) return;
            double[] uv = s.uvs();
            MappingSnapshot snap = s.snapshot();
            Mesh mesh = Mesh.of(s.mesh().positions().clone(), s.mesh().triangles().clone());
            boolean fill = s.project().mapping().fillsOutside();
            Thread t = new Thread(() -> {
                BufferedImage tex = fill ? ImageFiles.toBufferedImage(RestOfHeadFill.prepare(ImageFiles.fromBufferedImage(photo),
                        mesh, snap, RestOfHeadFill.Config.DEFAULT).texture()) : photo;
                if (StartMapCache.write(new StartMapCache.Entry(uv, tex))) StartupTiming.mark("start-up mapping cached");
            }, "facefit-start-map-cache");
            t.setDaemon(true);
            t.setPriority(Thread.MIN_PRIORITY);
            t.start();
        });
    }
}
