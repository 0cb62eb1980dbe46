package org.facefit.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.HeadLandmarks;
import org.facefit.correspond.SurfacePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.FeatureMap;
import org.facefit.landmarks.LandmarkOverlay;
import org.facefit.landmarks.LandmarkResult;
import org.facefit.landmarks.MeshPointFinder;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Feature points found on a head from its front render (real OpenGL, real models), on the embedded
 * head, against its checked landmarks (en, ex, ch) and the default project's lid and lip vertices.
 * The render with the landmarks drawn is written to target/front-view-landmarks.png.
 */
@Tag("gl")
class FrontViewLandmarksTest {
    /** The done-when target: mean distance to the checked points, decimetres. */
    static final double MEAN_DM = 0.05;
    /** No single lid, lip or corner point further than this, decimetres. */
    static final double MAX_DM = 0.15;

    @Test
    void embeddedHeadPointsNearTheCheckedOnes() throws Exception {
        Mesh head = EmbeddedData.genericHead();
        FrontView view = FrontView.render(head, 768);
        LandmarkResult r;
        try (FaceModels models = FaceModels.load()) {
            r = new PhotoLandmarker(models).landmarks(view.image());
        }
        Files.createDirectories(Path.of("target"));
        assertTrue(r.found(), "front render of the embedded head: " + LandmarkResult.NO_FACE);
        List<SuggestedPoint> pts = PointSuggester.embedded().suggest(r.require());
        ImageFiles.writePng(LandmarkOverlay.draw(view.image(), r, pts), Path.of("target", "front-view-landmarks.png"));
        Map<String, SurfacePoint> lifted = MeshPointFinder.lift(pts, view::pick, view.depthTolerance(), view::rim);
        assertEquals(pts.size(), lifted.size(), "every point lands on the surface");

        HeadLandmarks checked = HeadLandmarks.embedded();
        double sum = 0, max = 0, border = 0;
        int n = 0, nb = 0;
        for (Correspondence c : Project.defaultProject().correspondences().all()) {
            double[] want = c.mesh().position(head, new double[3]);
            double[] got = lifted.get(c.name()).position(head, new double[3]);
            double d = Math.sqrt(sq(want[0] - got[0]) + sq(want[1] - got[1]) + sq(want[2] - got[2]));
            if (c.name().startsWith(FeatureMap.BORDER_PREFIX)) {
                border += d;
                nb++;
                continue;
            }
            if (checked.all().containsKey(c.name())) {
                assertEquals(checked.vertex(c.name()), c.mesh().vertex(), c.name() + " is the checked landmark vertex");
            }
            sum += d;
            max = Math.max(max, d);
            n++;
        }
        System.out.printf("embedded head: lid/lip/corner points mean %.4f dm, max %.4f dm (%d); face border mean %.4f dm (%d)%n",
                sum / n, max, n, border / nb, nb);
        assertTrue(sum / n <= MEAN_DM, "mean " + sum / n + " dm");
        assertTrue(max <= MAX_DM, "max " + max + " dm");
    }

    private static double sq(double v) { return v * v; }
}
