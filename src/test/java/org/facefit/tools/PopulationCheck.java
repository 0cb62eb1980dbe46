package org.facefit.tools;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Locale;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;

/**
 * Prints the anthropometry of the built-in population against the Weinberg 2016 norms (share of
 * values within ±2 SD, per measurement the mean z) and the face space's mode counts and build time:
 * the figures of docs/facespace.md.
 */
public final class PopulationCheck {
    /** The measurement groups of the report. */
    static final Map<String, List<String>> GROUPS = new LinkedHashMap<>();

    static {
        GROUPS.put("eyes", List.of("ex-ex", "en-en", "ex-en"));
        GROUPS.put("face", List.of("n-gn", "zy-zy", "go-go", "ft-ft"));
        GROUPS.put("nose", List.of("sbal-sbal", "al-al", "n-prn", "n-sn", "ac-prn", "sn-prn"));
        GROUPS.put("lips", List.of("sti-li", "sn-ls", "ch-ch", "cph-cph", "sn-sts", "ls-sts", "li-sl"));
    }

    public static void main(String[] args) throws Exception {
        long t0 = System.nanoTime();
        ReferenceModel ref = ReferenceModel.embedded();
        TargetLibrary lib = TargetLibrary.embedded();
        long t1 = System.nanoTime();
        PopulationSampler.Config cfg = PopulationSampler.Config.defaults();
        // an optional σ of the region modifiers, to compare spreads
        if (args.length > 0) cfg = new PopulationSampler.Config(200, 1, Double.parseDouble(args[0]), 0.25, 1.0 / 3, 0.5, 0.15);
        List<double[]> faces = new PopulationSampler(lib, ref.mesh().positions()).sampleAligned(cfg, ref);
        long t2 = System.nanoTime();
        FaceSpace fs = FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
        long t3 = System.nanoTime();
        System.out.printf(Locale.ROOT, "load targets %.2f s, sample %.2f s, build %.2f s%n", (t1 - t0) / 1e9, (t2 - t1) / 1e9,
                (t3 - t2) / 1e9);
        System.out.println("global: " + fs.global());
        System.out.printf(Locale.ROOT, "total variance: global %.4f (mesh units², summed over coordinates)%n",
                fs.global().totalVariance());
        for (FaceRegion r : FaceRegion.values()) System.out.println(r + ": " + fs.region(r));
        for (String sex : new String[] {"F", "M"}) {
            ConstraintSet set = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, sex);
            FaceMeasurer m = new FaceMeasurer(set, 100);
            int nm = set.measurements().size(), np = set.proportions().size();
            double[] zsum = new double[nm], zabs = new double[nm];
            int in = 0, all = 0, inP = 0, allP = 0;
            for (double[] f : faces) {
                AnthropometryReport rep = m.measure(f, ref.landmarks());
                for (int i = 0; i < nm; i++) {
                    double z = rep.measurements().get(i).z();
                    zsum[i] += z;
                    all++;
                    if (Math.abs(z) <= 2) in++;
                }
                for (AnthropometryReport.ProportionValue p : rep.proportions()) {
                    if (Double.isNaN(p.z())) continue;
                    allP++;
                    if (Math.abs(p.z()) <= 2) inP++;
                }
            }
            System.out.printf(Locale.ROOT, "%s: measurements within ±2 SD %.1f %% (%d values), proportions %.1f %% (%d)%n",
                    sex, 100.0 * in / all, all, 100.0 * inP / allP, allP);
            for (Map.Entry<String, List<String>> g : GROUPS.entrySet()) {
                int gin = 0, gall = 0;
                for (double[] f : faces) {
                    AnthropometryReport rep = m.measure(f, ref.landmarks());
                    for (AnthropometryReport.MeasuredValue v : rep.measurements()) {
                        if (!g.getValue().contains(v.measurement().id())) continue;
                        gall++;
                        if (Math.abs(v.z()) <= 2) gin++;
                    }
                }
                System.out.printf(Locale.ROOT, "  %-6s %5.1f %% within ±2 SD (%d values: %s)%n", g.getKey(), 100.0 * gin / gall, gall,
                        String.join(", ", g.getValue()));
            }
            AnthropometryReport refRep = m.measure(ref.mesh().positions(), ref.landmarks());
            for (int i = 0; i < nm; i++) {
                System.out.printf(Locale.ROOT, "  %-10s reference %7.2f mm (z %5.2f)   population mean z %5.2f%n",
                        set.measurements().get(i).id(),
                        refRep.measurements().get(i).value(), refRep.measurements().get(i).z(), zsum[i] / faces.size());
            }
        }
    }
}
