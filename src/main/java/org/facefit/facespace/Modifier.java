package org.facefit.facespace;

/**
 * One MakeHuman modifier (a slider of MakeHuman's modelling tab): either a pair of opposite targets
 * ({@code nose-scale-horiz-decr} / {@code -incr}) driven by a weight in [−1, 1], or a single target
 * ({@code head-oval}) driven by a weight in [0, 1].
 *
 * @param group the MakeHuman group (head, forehead, eyebrows, eyes, nose, mouth, chin, cheek)
 * @param name  the target stem, with both ends for a pair ({@code nose-trans-down|up})
 * @param low   the target at weight −1, or null for a single-target modifier
 * @param high  the target at weight +1 (the only target of a single-target modifier)
 */
public record Modifier(String group, String name, MorphTarget low, MorphTarget high) {
    /** Whether the weight may be negative. */
    public boolean isPair() {
        return low != null;
    }

    /** Which side of the face the modifier acts on: 'l', 'r', or 'm' for both / the midline. */
    public char side() {
        return name.startsWith("l-") ? 'l' : name.startsWith("r-") ? 'r' : 'm';
    }

    /** Adds the modifier at this weight (clamped to its range) to flat #V by 3 positions. */
    public void apply(double[] positions, double weight) {
        double w = Math.max(isPair() ? -1 : 0, Math.min(1, weight));
        if (w > 0) high.addTo(positions, w);
        else if (w < 0) low.addTo(positions, -w);
    }
}
