package org.facefit.tools;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.NormFit;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;

/**
 * Fits the region modifiers' mean weights to the Weinberg 2016 norms ({@link NormFit}) and writes
 * them to src/main/resources{@value PopulationSampler#MEANS_RESOURCE} (docs/facespace.md, the population).
 */
public final class NormFitBuilder {
    static final Path OUT = Path.of("src/main/resources" + PopulationSampler.MEANS_RESOURCE);

    public static void main(String[] args) throws Exception {
        ReferenceModel ref = ReferenceModel.embedded();
        AnthropometryTable t = AnthropometryTable.embedded();
        long t0 = System.nanoTime();
        Map<String, Double> means = NormFit.fit(TargetLibrary.embedded(), ref.mesh().positions(), ref,
                t.constraintSet(SourceSet.WEINBERG_2016, "F"), t.constraintSet(SourceSet.WEINBERG_2016, "M"), 100);
        System.out.printf(Locale.ROOT, "fit %.1f s%n", (System.nanoTime() - t0) / 1e9);
        ObjectMapper om = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = om.createObjectNode();
        root.put("format", "facefit-modifier-means");
        root.put("version", 1);
        root.put("note", "Mean weights of the MakeHuman region modifiers (feature key: l-/r- dropped), fitted by "
                + "org.facefit.facespace.NormFit to the mean of the Weinberg 2016 women's and men's norms; written by "
                + "org.facefit.tools.NormFitBuilder. Ridge " + NormFit.RIDGE + ", |weight| <= " + NormFit.MAX_WEIGHT + ".");
        ObjectNode m = root.putObject("means");
        means.forEach((k, v) -> {
            if (Math.abs(v) >= 5e-4) m.put(k, Math.round(v * 1000) / 1000.0);
        });
        om.writeValue(OUT.toFile(), root);
        means.entrySet().stream().filter(e -> Math.abs(e.getValue()) >= 0.05)
                .forEach(e -> System.out.printf(Locale.ROOT, "  %-40s %+.3f%n", e.getKey(), e.getValue()));
    }
}
