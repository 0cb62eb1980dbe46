package org.facefit.ui.edit;

import java.util.List;
import java.util.function.BooleanSupplier;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.Correspondences;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.mesh.Mesh;
import org.facefit.template.FeatureTemplate;

/**
 * What the editing controllers need from the mapping (FaceFit paper §4.3 mapping, §4.4 templates):
 * the current mesh and its UVs, the correspondences and contours, and the template parameters.
 * {@link SessionEditModel} implements it on {@code org.facefit.mapping.MappingSession}; the controller
 * states never talk to the session directly, so they are tested on the real session with no window.
 *
 * <p>Calling order during a drag: {@link #beginDrag()}, then many {@link #moveTexturePoint} or
 * {@link #dragTemplate} steps (each updates the mapping live), then {@link #endDrag()}.
 */
public interface EditModel {
    /** The mesh shown (deformed by the templates); its positions change during a template drag. */
    Mesh mesh();

    /** Texture size in pixels (texture points are in pixels, x right, y down). */
    int textureWidth();

    int textureHeight();

    /** Current UVs, #V by 2 (a copy). */
    double[] uvs();

    /** The correspondences (read them; change them only through this interface). */
    Correspondences correspondences();

    List<FeatureContour> contours();

    /** Adds a correspondence at the end of the list and, if {@code contour} is not null, at {@code position} in that contour. */
    Correspondence addCorrespondence(SurfacePoint mesh, TexturePoint texture, String name, FeatureContour.Name contour, int position);

    /**
     * Removes a correspondence and its place in the contours; an IllegalArgumentException (one line)
     * if a contour would become too small, nothing changed.
     */
    void removeCorrespondence(int id);

    /** Moves a texture end: the cheap remap (no re-flattening). */
    void moveTexturePoint(int id, TexturePoint p);

    /**
     * Moves a mesh end; the parameterization is recomputed (possibly slow: call off the event thread if
     * needed). A move that makes the project unmappable is undone and throws an IllegalArgumentException
     * with a one-line reason.
     */
    void moveMeshPoint(int id, SurfacePoint p);

    /** Replaces all correspondences and contours (undo/redo) and re-runs the mapping. */
    void restore(List<Correspondence> correspondences, List<FeatureContour> contours);

    /** Why the last change could not be mapped (the change itself was kept; undo it), or null. */
    default String problem() { return null; }

    /** Names of the templates ("mouth", "left-eye", …). */
    List<String> templateNames();

    /** The live template (read only; change it through {@link #dragTemplate}). */
    FeatureTemplate template(String name);

    void beginDrag();

    /** One drag step: sets the parameters (order of {@link FeatureTemplate#parameterNames()}), deforms, re-flattens, remaps. */
    void dragTemplate(String name, double[] parameters);

    void endDrag();

    /**
     * Slow post-processing started by {@link #endDrag()} (the session's untangle) consults {@code stop}
     * and ends early once it is true, leaving the model unsettled ({@link #isSettled()}). Default: no
     * such work.
     */
    default void setStop(BooleanSupplier stop) { }

    /** Whether the last {@link #endDrag()} or {@link #settle()} was stopped early ({@link #setStop}). */
    default boolean wasStopped() { return false; }

    /** Whether the shown mapping is final (not a linear map waiting for its untangle). */
    default boolean isSettled() { return true; }

    /** Finishes the mapping where a stopped {@link #endDrag()} left it (the untangle); a no-op when settled. */
    default void settle() { }

    /** Sets parameters outside a drag (spinners, undo/redo): deform + map once. */
    void setTemplate(String name, double[] parameters);

    /** Whether the feature is open (mouth: five curves; closed: the middle ones merged). */
    boolean isOpen(String name);

    void setOpen(String name, boolean open);
}
