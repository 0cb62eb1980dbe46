package org.facefit.craft.script;

import java.util.ArrayList;
import java.util.List;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullMode;

/**
 * Applies a craft script to a session: each pull is one gesture, dragged in {@link CraftScript#steps}
 * equal steps (as a hand would, so the rotations of β follow the surface) and ended. Deterministic:
 * the same script on the same face, options and face space gives the same face to the last bit.
 */
public final class ScriptRunner {
    /** What one pull did: the grabbed vertex's displacement asked and obtained, mm. */
    public record PullResult(ScriptPull pull, PullMode mode, int vertex, double askedMm, double movedMm) {
    }

    private ScriptRunner() {
    }

    /**
     * Runs every pull.
     *
     * @param mmPerUnit millimetres per mesh unit (100 for the decimetre head)
     * @param override  a mode for every pull (the command line's --mode), or null to use the script's
     */
    public static List<PullResult> run(CraftScript script, CraftSession session, double mmPerUnit, PullMode override)
            throws CraftScriptException {
        List<PullResult> out = new ArrayList<>();
        for (ScriptPull p : script.pulls()) {
            PullMode mode = override != null ? override : p.mode() != null ? p.mode() : script.mode();
            if (mode != PullMode.NONE && !session.hasFaceSpace()) throw new CraftScriptException(p.where() + ": mode " + mode.id()
                    + " needs the face space, which this face does not have (use mode none)");
            int v = p.curve() != null ? session.face().curves().get(p.curve())[p.point()] : p.vertex();
            double[] before = session.positions();
            if (p.curve() != null) session.beginCurvePull(p.curve(), p.point(), mode);
            else session.beginVertexPull(p.vertex(), mode);
            double[] d = p.moveMm();
            for (int s = 1; s <= script.steps(); s++) {
                double f = (double) s / script.steps() / mmPerUnit;
                session.drag(d[0] * f, d[1] * f, d[2] * f);
            }
            session.endPull();
            double[] after = session.positions();
            double dx = after[3 * v] - before[3 * v], dy = after[3 * v + 1] - before[3 * v + 1], dz = after[3 * v + 2] - before[3 * v + 2];
            out.add(new PullResult(p, mode, v, Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]),
                    Math.sqrt(dx * dx + dy * dy + dz * dz) * mmPerUnit));
        }
        return out;
    }
}
