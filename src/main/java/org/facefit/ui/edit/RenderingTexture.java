package org.facefit.ui.edit;

import java.awt.image.BufferedImage;
import java.util.function.Consumer;
import javax.swing.SwingWorker;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.mapping.MappingSession;
import org.facefit.mapping.MappingSnapshot;
import org.facefit.mesh.Mesh;
import org.facefit.texture.RestOfHeadFill;

/**
 * Keeps the 3D view's texture the rendering texture of the editor's mapping ({@link RestOfHeadFill}:
 * the photo with the unusable rest-of-head pixels filled) while the texture panel keeps the photo.
 * The fill is recomputed when the mapping has settled (not during a drag, not while the end of a drag
 * runs in the background) and some vertex's UV moved by at least {@link #REFRESH_PX} texture pixels
 * since the last fill; it runs off the event thread (45–200 ms for the 512² portrait on a loaded 2-core machine),
 * a newer request winning over an older one.
 */
final class RenderingTexture {
    /** A UV move (texture pixels, largest over the vertices) below which the last fill is kept. */
    static final double REFRESH_PX = 0.5;

    private final Consumer<BufferedImage> show;
    private BufferedImage photoImage;
    private InterleavedU8 photo;
    private double[] filledUv;
    private boolean filledShown;
    private int generation;
    /** The session whose mapping the view shows with this photo ({@link #shownWith}); updates of any other are dropped. */
    private MappingSession shownSession;

    /** {@code show}: gives the view its texture (event thread). */
    RenderingTexture(Consumer<BufferedImage> show) {
        this.show = show;
    }

    /** The photo the window shows (the picking texture); the next {@link #update} fills again. */
    void photoShown(BufferedImage image) {
        photoImage = image;
        photo = image == null ? null : ImageFiles.fromBufferedImage(image);
        filledUv = null;
        filledShown = false;
        shownSession = null;
        generation++;
    }

    /**
     * Called on the event thread after the controller's model changed. Only the session shown with the photo fills: a
     * retired one (its controller still reports its last changes) would put the new photo on the previous mapping.
     */
    void update(EditController controller, MappingSession session) {
        if (photo == null || session == null || session != shownSession) return;
        if (controller.isBusy() || session.isDragging() || !session.isSettled()) return;
        if (!session.project().mapping().fillsOutside()) {
            if (filledShown) { show.accept(photoImage); filledShown = false; }
            filledUv = null;
            return;
        }
        if (photo.width != session.textureWidth() || photo.height != session.textureHeight()) return;
        double[] uv = session.uvs();
        if (filledUv != null && largestMovePx(filledUv, uv, photo.width, photo.height) < REFRESH_PX) return;
        MappingSnapshot snap = session.snapshot();
        filledUv = snap.uv();
        Mesh mesh = Mesh.of(session.mesh().positions().clone(), session.mesh().triangles().clone());
        InterleavedU8 source = photo;
        int mine = ++generation;
        new SwingWorker<BufferedImage, Void>() {
            @Override protected BufferedImage doInBackground() {
                return ImageFiles.toBufferedImage(RestOfHeadFill.prepare(source, mesh, snap, RestOfHeadFill.Config.DEFAULT).texture());
            }
            @Override protected void done() {
                if (mine != generation) return;
                try {
                    show.accept(get());
                    filledShown = true;
                } catch (Exception e) {
                    // the fill is cosmetic: the view keeps the photo
                }
            }
        }.execute();
    }

    /**
     * The rendering texture of a session just built, made on the calling thread (the build's background thread,
     * before the session is shown), or null when the fill is off or does not apply yet (another texture size, a
     * mapping not settled): then the view gets the photo and {@link #update} fills later.
     */
    static BufferedImage prepare(BufferedImage photoImage, MappingSession session) {
        if (photoImage == null || !session.isSettled() || !session.project().mapping().fillsOutside()) return null;
        if (photoImage.getWidth() != session.textureWidth() || photoImage.getHeight() != session.textureHeight()) return null;
        Mesh mesh = Mesh.of(session.mesh().positions().clone(), session.mesh().triangles().clone());
        return ImageFiles.toBufferedImage(RestOfHeadFill.prepare(ImageFiles.fromBufferedImage(photoImage), mesh, session.snapshot(),
                RestOfHeadFill.Config.DEFAULT).texture());
    }

    /** The shown session is being replaced: no fill of it reaches the view any more. */
    void retire() {
        shownSession = null;
        generation++;
    }

    /** The view was given {@code filled} ({@link #prepare} of {@code session}; null: the photo) together with the session's UVs. */
    void shownWith(MappingSession session, BufferedImage filled) {
        generation++;
        shownSession = session;
        filledUv = filled == null ? null : session.snapshot().uv();
        filledShown = filled != null;
    }

    static double largestMovePx(double[] a, double[] b, int width, int height) {
        if (a.length != b.length) return Double.POSITIVE_INFINITY;
        double max = 0;
        for (int k = 0; k < a.length; k += 2) {
            max = Math.max(max, Math.abs(a[k] - b[k]) * width);
            max = Math.max(max, Math.abs(a[k + 1] - b[k + 1]) * height);
        }
        return max;
    }
}
