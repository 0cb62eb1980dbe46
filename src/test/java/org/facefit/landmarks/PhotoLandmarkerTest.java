package org.facefit.landmarks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The pipeline on the real models against MediaPipe's own landmarks of the two portraits. */
class PhotoLandmarkerTest {
    /**
     * Mean distance to MediaPipe's 468 mesh points, as a fraction of the outer eye distance. The
     * reference was computed with MediaPipe's attention variant of the mesh model (refine_landmarks),
     * which ONNX Runtime cannot run; the plain model differs from it by about 2 % of the eye distance.
     */
    static final double MESH_MEAN_TOLERANCE = 0.03;
    /** Distance of each iris centre to MediaPipe's, as a fraction of the outer eye distance. */
    static final double IRIS_TOLERANCE = 0.03;

    static FaceModels models;

    @BeforeAll
    static void load() { models = FaceModels.load(); }

    @AfterAll
    static void close() { models.close(); }

    @Test
    void astronautMatchesMediaPipe() throws Exception {
        check(Portraits.astronaut(), Portraits.astronautReference(), "astronaut");
    }

    @Test
    void bidenMatchesMediaPipe() throws Exception {
        check(Portraits.biden(), Portraits.bidenReference(), "biden");
    }

    private static void check(InterleavedU8 photo, double[][] ref, String what) {
        LandmarkResult r = new PhotoLandmarker(models).landmarks(photo);
        assertTrue(r.found(), what + ": " + LandmarkResult.NO_FACE);
        FaceLandmarks lm = r.require();
        double scale = lm.outerEyeDistance(), sum = 0, max = 0;
        for (int i = 0; i < FaceLandmarks.MESH_POINTS; i++) {
            double d = Math.hypot(lm.x(i) - ref[i][0], lm.y(i) - ref[i][1]);
            sum += d;
            max = Math.max(max, d);
        }
        double mean = sum / FaceLandmarks.MESH_POINTS;
        double iris0 = Math.hypot(lm.x(468) - ref[468][0], lm.y(468) - ref[468][1]);
        double iris1 = Math.hypot(lm.x(473) - ref[473][0], lm.y(473) - ref[473][1]);
        System.out.printf("%s: mesh mean %.3f px max %.3f px, irises %.2f %.2f px, eye distance %.1f px, presence %.3f%n",
                what, mean, max, iris0, iris1, scale, lm.presence());
        assertTrue(mean < MESH_MEAN_TOLERANCE * scale, what + ": mean " + mean);
        assertTrue(iris0 < IRIS_TOLERANCE * scale && iris1 < IRIS_TOLERANCE * scale, what + ": irises " + iris0 + ", " + iris1);
        assertEquals(0, r.others().size(), what + ": other faces " + r.others());
    }
}
