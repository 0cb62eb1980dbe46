package org.facefit.mapping;

import java.util.ArrayList;
import java.util.List;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.project.Project;

/**
 * The edits of a project's correspondences that change which points drive the mapping (adding one
 * to a contour, removing one from the project and its contours). They write the project only; the
 * session precomputes and maps again after each.
 */
final class CorrespondenceEdits {
    private CorrespondenceEdits() {
    }

    /**
     * Adds a correspondence and inserts it into {@code contour} at {@code indexInContour} (0 … size).
     *
     * @return the new correspondence's id
     */
    static int addToContour(Project project, FeatureContour.Name contour, int indexInContour, SurfacePoint meshPoint,
            TexturePoint texturePoint, String name) {
        FeatureContour fc = project.contour(contour).orElseThrow(() ->
                new IllegalArgumentException("the project has no " + contour + " contour"));
        if (indexInContour < 0 || indexInContour > fc.size()) {
            throw new IllegalArgumentException("index " + indexInContour + " is outside 0.." + fc.size());
        }
        Correspondence c = project.correspondences().add(meshPoint, texturePoint, name);
        List<Integer> ids = new ArrayList<>(fc.ids());
        ids.add(indexInContour, c.id());
        project.setContour(fc.withIds(ids));
        return c.id();
    }

    /** Removes a correspondence and its place in any contour; a closed contour keeps at least 3 points. */
    static void remove(Project project, int id) {
        for (FeatureContour fc : project.contours()) {
            if (!fc.ids().contains(id)) continue;
            List<Integer> ids = new ArrayList<>(fc.ids());
            ids.remove(Integer.valueOf(id));
            if (fc.closed() && ids.size() < 3) {
                throw new IllegalArgumentException("contour " + fc.name() + " would keep fewer than 3 points");
            }
            project.setContour(fc.withIds(ids));
        }
        project.correspondences().remove(id);
    }
}
