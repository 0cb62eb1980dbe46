package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.param.untangle.Untangler;
import org.facefit.quality.MappingQuality;
import org.junit.jupiter.api.Test;

/**
 * The untangle at the end of a template drag ({@link UntangleStage#run} after a change of the
 * head's shape) starts from the previous fold-free map away from the deformed region and from the
 * linear map near it: fold-free, as good as a cold untangle, with less work.
 */
class UntangleAfterDragTest {
    /** The warm result's face stretch (Sander L2) may exceed the cold one's by at most this factor. */
    static final double MAX_STRETCH_RATIO = 1.05;

    private static MappingSession draggedMouth(boolean warm) {
        MappingSession s = MappingSessionTest.session().warmUntangle(warm);
        s.solve();
        s.fitTemplates();
        double[] q = s.templateParameters(MappingSession.MOUTH);
        q[0] *= 1.06;  // wider
        q[1] += 0.01;  // and raised
        s.setTemplateParameters(MappingSession.MOUTH, q);
        s.endDrag();
        return s;
    }

    @Test
    void untangleAfterATemplateDragIsWarmAwayFromTheDeformedRegion() {
        MappingSession warm = draggedMouth(true), cold = draggedMouth(false);
        MappingSessionTest.assertFoldFree(warm, "warm after a mouth drag");
        MappingSessionTest.assertFoldFree(cold, "cold after a mouth drag");
        Untangler.Result w = warm.untangleResult(), c = cold.untangleResult();
        MappingQuality qw = warm.faceQuality(), qc = cold.faceQuality();
        System.out.println("after a mouth drag: warm " + w + " " + qw.summary() + "\ncold " + c + " " + qc.summary());
        assertTrue(w.lbfgsIterations() < c.lbfgsIterations(),
                "warm " + w.lbfgsIterations() + " L-BFGS iterations, cold " + c.lbfgsIterations());
        assertTrue(qw.stretchL2() <= MAX_STRETCH_RATIO * qc.stretchL2(), "stretch warm " + qw.stretchL2() + ", cold " + qc.stretchL2());
    }
}
