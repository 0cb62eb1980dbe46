package org.facefit.mapping;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The undoable state of a session's templates: template name → parameter vector (in the order of
 * {@link MappingSession#templateParameterNames}). Immutable; the mesh shape is a function of it.
 */
public record TemplateState(Map<String, double[]> parameters) {
    public TemplateState {
        Map<String, double[]> m = new LinkedHashMap<>();
        parameters.forEach((k, v) -> m.put(k, v.clone()));
        parameters = Collections.unmodifiableMap(m);
    }

    /** A copy of one template's parameters, or null. */
    public double[] of(String name) {
        double[] p = parameters.get(name);
        return p == null ? null : p.clone();
    }
}
