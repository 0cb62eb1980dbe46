package org.facefit.project;

import java.util.Collections;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * The saved state of one feature template (the paper's §4.4): whether the feature is open
 * (open mouth: five curves; closed: the middle curves merged) and its named parameters, e.g.
 * {@code L_M}, {@code w_1}, {@code h_1} of Eq. 2, in the template's own units (decimetres for
 * lengths on the generic head).
 */
public record TemplateSettings(boolean open, Map<String, Double> parameters) {
    public TemplateSettings {
        Objects.requireNonNull(parameters, "parameters");
        TreeMap<String, Double> copy = new TreeMap<>();
        for (Map.Entry<String, Double> e : parameters.entrySet()) {
            if (e.getValue() == null || !Double.isFinite(e.getValue())) throw new IllegalArgumentException("template parameter "
                    + e.getKey() + " must be a finite number");
            copy.put(e.getKey(), e.getValue());
        }
        parameters = Collections.unmodifiableMap(copy);
    }

    /** An open feature with no parameters yet (the template's defaults apply). */
    public static TemplateSettings openDefaults() {
        return new TemplateSettings(true, Map.of());
    }
}
