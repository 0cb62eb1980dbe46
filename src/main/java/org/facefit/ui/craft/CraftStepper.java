package org.facefit.ui.craft;

import java.util.Locale;
import java.util.Optional;
import java.util.function.Consumer;
import java.util.stream.IntStream;
import javax.swing.JFrame;
import org.facefit.craft.CraftGesture;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullHandle;
import org.facefit.craft.PullStages;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.ui.teach.craft.PullStepperDialog;

/**
 * Craft → Step through a pull…: the stages of the session's last pull ({@link PullStages}, replayed
 * in {@link #STEPS} steps in every mode from the face it started from) in a
 * {@link PullStepperDialog}. When the last step of the history is not a pull (nothing pulled yet, a
 * reset, an undo) it shows {@link #DEMO} from the face as it is.
 */
final class CraftStepper {
    /** Drag steps of the replayed pull (the FiberMesh rotation of β follows the steps). */
    static final int STEPS = 8;
    /** The pull shown when there is no last pull: the lower lip's middle point down and forward (mm). */
    static final double[] DEMO_MM = {0, -3, 1};
    /** What {@link #DEMO_MM} grabs. */
    static final ContourCurve DEMO = ContourCurve.LOWER_LIP;

    private CraftStepper() {
    }

    static PullStepperDialog open(JFrame window, CraftResources r, Consumer<String> status) {
        CraftSession s = r.session();
        Optional<PullStages> last = s.lastPullStages(STEPS);
        PullStages st;
        String what;
        if (last.isPresent()) {
            st = last.get();
            CraftGesture g = s.gestures().get(s.gestures().size() - 1);
            what = describe(st.handle(), st.pull()) + ", pulled in " + g.mode().id() + " mode";
        } else {
            int[] chain = s.face().curve(DEMO);
            int i = chain.length / 2;
            double[] d = new double[3];
            for (int k = 0; k < 3; k++) d[k] = DEMO_MM[k] / CraftResources.MM_PER_UNIT;
            PullHandle h = PullHandle.curvePoint(DEMO, i, chain[i]);
            st = s.stagesOf(s.positions(), h, d, STEPS);
            what = "example: " + describe(h, d);
            status.accept("No last pull to show (pull a curve first): stepping through an example pull of the lower lip");
        }
        int[] frame = java.util.Arrays.stream(FaceRegion.values()).flatMapToInt(g -> IntStream.of(r.reference().region(g)))
                .distinct().sorted().toArray();
        return PullStepperDialog.open(window, st, s.mesh().triangles(), frame, what);
    }

    static String describe(PullHandle h, double[] pull) {
        double len = Math.sqrt(pull[0] * pull[0] + pull[1] * pull[1] + pull[2] * pull[2]) * CraftResources.MM_PER_UNIT;
        String grabbed = h.onCurve() ? h.curve().name().toLowerCase(Locale.ROOT).replace('_', ' ') + " point " + h.curveIndex()
                : "vertex " + h.vertex();
        return String.format(Locale.ROOT, "%s by %.1f mm", grabbed, len);
    }
}
