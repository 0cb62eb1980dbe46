package org.facefit.landmarks;

import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.project.Project;

/**
 * Projects from suggested points: the default project's correspondences and contours (same ids,
 * names and mesh points) with every texture point placed from a photo's landmarks, and optionally
 * every mesh point placed on another head.
 */
public final class ProjectSuggester {
    private ProjectSuggester() {
    }

    /** The default project on the embedded head with the photo {@code textureSource} and the suggested texture points. */
    public static Project newProject(String textureSource, List<SuggestedPoint> points) {
        Project p = Project.defaultProject();
        p.setTextureSource(textureSource);
        for (Map.Entry<Integer, TexturePoint> e : texturePoints(p, points).entrySet()) {
            p.correspondences().moveTexturePoint(e.getKey(), e.getValue());
        }
        return p;
    }

    /** Moves every mesh point named in {@code meshPoints} and sets the mesh source. */
    public static void placeMesh(Project p, String meshSource, Map<String, SurfacePoint> meshPoints) {
        p.setMeshSource(meshSource);
        for (Map.Entry<Integer, SurfacePoint> e : meshPointsById(p, meshPoints).entrySet()) {
            p.correspondences().moveMeshPoint(e.getKey(), e.getValue());
        }
    }

    /** Correspondence id → suggested texture point, for each correspondence whose name was suggested. */
    public static Map<Integer, TexturePoint> texturePoints(Project p, List<SuggestedPoint> points) {
        Map<String, SuggestedPoint> byName = new HashMap<>();
        for (SuggestedPoint s : points) byName.put(s.name(), s);
        Map<Integer, TexturePoint> out = new LinkedHashMap<>();
        for (Correspondence c : p.correspondences().all()) {
            SuggestedPoint s = c.name() == null ? null : byName.get(c.name());
            if (s != null) out.put(c.id(), new TexturePoint(s.x(), s.y()));
        }
        return out;
    }

    /** Correspondence id → mesh point, for each correspondence whose name is in {@code meshPoints}. */
    public static Map<Integer, SurfacePoint> meshPointsById(Project p, Map<String, SurfacePoint> meshPoints) {
        Map<Integer, SurfacePoint> out = new LinkedHashMap<>();
        for (Correspondence c : p.correspondences().all()) {
            SurfacePoint s = c.name() == null ? null : meshPoints.get(c.name());
            if (s != null) out.put(c.id(), s);
        }
        return out;
    }
}
