package org.facefit.craft.script;

import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;

/**
 * One pull of a craft script.
 *
 * @param curve  the pulled curve, or null for pulling anywhere
 * @param point  the curve point (chain index), −1 when pulling anywhere
 * @param vertex the pulled vertex when pulling anywhere, −1 for a curve
 * @param moveMm the grabbed point's displacement, millimetres
 * @param mode   the pull's mode, or null for the script's default
 * @param where  "file:line:column" of the pull in the script, for messages
 */
public record ScriptPull(ContourCurve curve, int point, int vertex, double[] moveMm, PullMode mode, String where) {
    public ScriptPull {
        moveMm = moveMm.clone();
    }

    @Override
    public double[] moveMm() { return moveMm.clone(); }
}
