package org.facefit.craft;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.Measurement;
import org.facefit.anthropometry.Proportion;

/**
 * The facial anthropometric error of the paper's Eq. 1,
 * FAE = Σ_{i ∈ C2} ‖v_i − coLandmark_i − prop_i × propFraction_i‖², as target positions for the
 * landmarks on a segment of interest.
 *
 * <p>For a landmark i on the SOI, every proportion of the norm table whose numerator is a distance
 * between i and another landmark (the co-landmark) and whose denominator is a distance between two
 * landmarks other than i gives one term (the paper's example: ex on the SOI, proportion ex–ex / n–sto,
 * propFraction the face's current n–sto, coLandmark the other ex): the target is
 * t = co + (prop × propFraction) · u, prop the proportion's norm, u the unit vector from the
 * co-landmark towards the landmark's pulled position (Eq. 1 fixes the distance; the direction is the
 * user's). A proportion with i in the denominator gives the mirror term, distance numerator / prop.
 * Depths to a line and angles are skipped (they have no single co-landmark).
 *
 * <p>Weights from the norms' SDs: the proportion's coefficient of variation cv is its SD over its
 * norm (the SD estimated as FaceMeasurer does, cv = √(cv_num² + cv_den²), when the table has none);
 * a term's relative weight is (0.05 / cv)² clamped to [0.1, 10], so a tight norm pulls harder than a
 * loose one, and a landmark's terms share {@link CraftOptions#faeShare} of its constraint weight in
 * these proportions. Proportions are unit-free, so the face's unit does not matter.
 */
public final class AnthropometricTargets {
    /** One term of Eq. 1. */
    public record Term(String proportion, String landmark, int vertex, int coVertex, int denA, int denB, boolean inverse,
                       double norm, double relativeWeight) {
    }

    private final List<Term> terms;

    private AnthropometricTargets(List<Term> terms) {
        this.terms = List.copyOf(terms);
    }

    /**
     * The terms of the landmarks among {@code vertices}.
     *
     * @param landmarks code → vertex of the face
     */
    public static AnthropometricTargets of(ConstraintSet set, Map<String, Integer> landmarks, int[] vertices) {
        java.util.Set<Integer> on = new java.util.HashSet<>();
        for (int v : vertices) on.add(v);
        Map<String, Measurement> byId = set.byId();
        List<Term> out = new ArrayList<>();
        for (Map.Entry<String, Integer> lm : landmarks.entrySet()) {
            if (!on.contains(lm.getValue())) continue;
            String code = lm.getKey();
            for (Proportion p : set.proportions()) {
                Measurement num = byId.get(p.numerator()), den = byId.get(p.denominator());
                if (!distance(num) || !distance(den)) continue;
                double cv = cv(p, num, den);
                double w = Math.max(0.1, Math.min(10, Math.pow(0.05 / cv, 2)));
                boolean inNum = involves(num, code), inDen = involves(den, code);
                Measurement own = inNum && !inDen ? num : inDen && !inNum ? den : null;
                if (own == null) continue;
                Measurement other = own == num ? den : num;
                Integer co = landmarks.get(coCode(own, code));
                Integer a = landmarks.get(other.from()), b = landmarks.get(other.to().get(0));
                if (co == null || a == null || b == null) continue;
                out.add(new Term(p.id(), code, lm.getValue(), co, a, b, own == den, p.mean(), w));
            }
        }
        return new AnthropometricTargets(out);
    }

    private static boolean distance(Measurement m) {
        return m != null && m.kind() != Measurement.Kind.ANGLE && m.to().size() == 1 && m.mean() > 0;
    }

    private static boolean involves(Measurement m, String code) {
        return m.from().equals(code) || m.to().get(0).equals(code);
    }

    private static String coCode(Measurement m, String code) {
        return m.from().equals(code) ? m.to().get(0) : m.from();
    }

    private static double cv(Proportion p, Measurement num, Measurement den) {
        if (p.sd() > 0 && p.mean() > 0) return p.sd() / p.mean();
        double a = num.hasSd() ? num.sd() / num.mean() : 0.1, b = den.hasSd() ? den.sd() / den.mean() : 0.1;
        return Math.max(1e-3, Math.sqrt(a * a + b * b));
    }

    /** No term (FAE off). */
    public static AnthropometricTargets none() {
        return new AnthropometricTargets(List.of());
    }

    /** Every term. */
    public List<Term> terms() { return terms; }

    /** Whether there is no term. */
    public boolean isEmpty() { return terms.isEmpty(); }

    /**
     * The target t of one term: co + (prop × propFraction)·u (see the class comment).
     *
     * @param current the face the co-landmark and the propFraction are measured on (the face at the start of the drag)
     * @param pulled  the landmark's pulled position (its C1 target), giving the direction u
     * @param out     x y z
     */
    public static void target(Term t, double[] current, double[] pulled, double[] out) {
        // the other measurement of the proportion, on the current face (in the denominator case the numerator)
        double fraction = dist(current, t.denA(), t.denB());
        double length = t.inverse() ? fraction / t.norm() : t.norm() * fraction;
        int co = t.coVertex();
        double ux = pulled[0] - current[3 * co], uy = pulled[1] - current[3 * co + 1], uz = pulled[2] - current[3 * co + 2];
        double len = Math.sqrt(ux * ux + uy * uy + uz * uz);
        if (!(len > 0)) {
            System.arraycopy(pulled, 0, out, 0, 3);
            return;
        }
        out[0] = current[3 * co] + length * ux / len;
        out[1] = current[3 * co + 1] + length * uy / len;
        out[2] = current[3 * co + 2] + length * uz / len;
    }

    private static double dist(double[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
