package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.data.EmbeddedData;
import org.facefit.param.untangle.Untangler;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/**
 * Adding (or removing) a correspondence changes the untangle stage's pins; its first run after
 * that starts from the previous fold-free map (newly pinned vertices set to the linear map) instead
 * of untangling the whole linear map again ({@link UntangleStage#run}).
 */
class UntangleAfterPinChangeTest {
    /** Texture offset (px at 512²) of the added nose-tip point from where the map already puts it. */
    static final double OFFSET_PX = 1.5;

    @Test
    void addingACorrespondenceUntanglesFromThePreviousMapWithLessWork() {
        MappingSession warm = MappingSessionTest.session();
        warm.solve();
        int nose = InteriorConstraintsTest.NOSE_TIP;
        double[] at = InteriorConstraintsTest.px(warm.uvs(), nose);
        TexturePoint t = new TexturePoint(at[0] + OFFSET_PX, at[1] - OFFSET_PX);

        warm.addInteriorCorrespondence(SurfacePoint.ofVertex(nose), t, "prn");
        warm.settle();
        MappingSessionTest.assertFoldFree(warm, "warm after adding a correspondence");
        Untangler.Result w = warm.untangleResult();

        Project p = Project.defaultProject();
        p.correspondences().add(SurfacePoint.ofVertex(nose), t, "prn");
        MappingSession cold = new MappingSession(p, EmbeddedData.genericHead(), 512, 512);
        cold.solve();
        MappingSessionTest.assertFoldFree(cold, "cold, same project");
        Untangler.Result c = cold.untangleResult();

        System.out.println("after a pin change: warm " + w + "\ncold " + c);
        assertTrue(w.lbfgsIterations() < c.lbfgsIterations(),
                "warm start " + w.lbfgsIterations() + " L-BFGS iterations, cold " + c.lbfgsIterations());
        double[] px = InteriorConstraintsTest.px(warm.uvs(), nose);
        assertTrue(Math.hypot(px[0] - t.x(), px[1] - t.y()) < MappingSessionTest.MAX_FEATURE_ERROR_PX, "nose tip lands on its point");
    }
}
