package org.facefit.anthropometry;

import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.Function;
import java.util.stream.Collectors;

/**
 * The measurements and proportions of one source and one sex: the norms a face is compared with
 * (the paper's "facial anthropometry proportion table", §2, after Farkas 1994). Norms of different
 * sources are never mixed in one set.
 */
public record ConstraintSet(SourceSet source, String sex, List<Measurement> measurements, List<Proportion> proportions) {
    public ConstraintSet {
        measurements = List.copyOf(measurements);
        proportions = List.copyOf(proportions);
    }

    /** The measurement with this id, if the set has it. */
    public Optional<Measurement> measurement(String id) {
        return measurements.stream().filter(m -> m.id().equals(id)).findFirst();
    }

    /** Measurements by id. */
    public Map<String, Measurement> byId() {
        return measurements.stream().collect(Collectors.toMap(Measurement::id, Function.identity(), (a, b) -> a));
    }

    /** Every landmark code the set's measurements use, in first-use order. */
    public Set<String> landmarks() {
        Set<String> out = new LinkedHashSet<>();
        for (Measurement m : measurements) out.addAll(m.landmarks());
        return out;
    }
}
