package org.facefit.craft.script;

import java.util.List;
import org.facefit.craft.PullMode;

/**
 * A craft script (docs/craft.md): the pulls to apply to the standard face, in order.
 *
 * @param name  the file, for messages
 * @param mode  the default mode of pulls that name none
 * @param steps drag steps per pull (each pull is dragged in this many equal steps, as a hand would)
 * @param fae   whether the anthropometric error term (Eq. 1) is on
 * @param pulls the pulls
 */
public record CraftScript(String name, PullMode mode, int steps, boolean fae, List<ScriptPull> pulls) {
    public static final String FORMAT = "facefit-craft-script";
    public static final int VERSION = 1;
    /** The default number of drag steps per pull. */
    public static final int DEFAULT_STEPS = 4;

    public CraftScript {
        pulls = List.copyOf(pulls);
    }

    /** The same script with another default mode. */
    public CraftScript withMode(PullMode m) {
        return new CraftScript(name, m, steps, fae, pulls);
    }
}
