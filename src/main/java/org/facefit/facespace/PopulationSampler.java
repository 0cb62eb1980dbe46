package org.facefit.facespace;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.SplittableRandom;
import java.util.stream.IntStream;
import org.facefit.data.EmbeddedData;

/**
 * Samples a population of faces in the reference topology from MakeHuman targets: the stand-in
 * for the paper's aligned face dataset (§2), built in so that the face space works out of the box.
 * Face i of a population is the base head plus, with weights drawn from a generator seeded by
 * {@link Config#seed()}:
 * <ul>
 * <li><b>macro</b>: ethnicity weights (w_african, w_asian, w_caucasian) ~ Dirichlet(1, 1, 1) and a
 *     gender g ~ U(0, 1); adds Σ_e w_e·((1 − g)·female_e + g·male_e) (MakeHuman's own mixing);</li>
 * <li><b>region modifiers</b> (head, forehead, eyebrows, eyes, nose, mouth, chin, cheek; rigid moves
 *     excluded): a pair's weight ~ N(μ_k, σ²) clamped to [−1, 1], μ_k the feature's mean weight
 *     fitted to the anthropometric norms ({@link NormFit}, bundled in {@link #MEANS_RESOURCE}); the
 *     left and right modifiers of one feature share that weight plus an asymmetry ~ N(0, (aσ)²) each; a single-target modifier
 *     (head-oval, head-round …) is on with probability p, weight ~ U(0, h);</li>
 * <li><b>face units</b>: each on with probability 1/2, weight |N(0, σ_u²)| clamped to [0, 1].</li>
 * </ul>
 */
public final class PopulationSampler {
    /**
     * The sampling's parameters.
     *
     * @param count       number of faces
     * @param seed        generator seed
     * @param sigma       σ of the region modifier weights
     * @param asymmetry   a: the left/right difference as a fraction of σ
     * @param shapeChance p: probability that a single-target modifier is on
     * @param shapeMax    h: its largest weight
     * @param unitSigma   σ_u of the face-unit weights
     */
    public record Config(int count, long seed, double sigma, double asymmetry, double shapeChance, double shapeMax, double unitSigma) {
        public static final int DEFAULT_COUNT = 200;
        public static final long DEFAULT_SEED = 1;

        /** The defaults: 200 faces, seed 1, σ 0.3, a 0.25, p 1/3, h 0.5, σ_u 0.15. */
        public static Config defaults() {
            return new Config(DEFAULT_COUNT, DEFAULT_SEED, 0.3, 0.25, 1.0 / 3, 0.5, 0.15);
        }

        public Config withCount(int n) { return new Config(n, seed, sigma, asymmetry, shapeChance, shapeMax, unitSigma); }

        public Config withSeed(long s) { return new Config(count, s, sigma, asymmetry, shapeChance, shapeMax, unitSigma); }

        /** Throws if a parameter is out of range. */
        public void checkValidity() {
            if (count < 1) throw new IllegalArgumentException("count must be at least 1, got " + count);
            if (!(sigma >= 0) || !(asymmetry >= 0) || !(unitSigma >= 0)) throw new IllegalArgumentException("sigmas must be >= 0");
            if (!(shapeChance >= 0 && shapeChance <= 1) || !(shapeMax >= 0 && shapeMax <= 1)) {
                throw new IllegalArgumentException("shape chance and weight must be in [0, 1]");
            }
        }
    }

    /** The bundled mean weights of the region modifiers ({@link NormFit}, written by org.facefit.tools.NormFitBuilder). */
    public static final String MEANS_RESOURCE = "/org/facefit/data/facespace/modifier-means.json";

    private final TargetLibrary library;
    private final double[] base;
    private final Map<String, Double> means;

    /**
     * A sampler round the bundled, norm-fitted mean weights ({@link #MEANS_RESOURCE}).
     *
     * @param library the targets
     * @param base    the reference head's #V by 3 positions, flat
     */
    public PopulationSampler(TargetLibrary library, double[] base) {
        this(library, base, embeddedMeans());
    }

    /**
     * @param library the targets
     * @param base    the reference head's #V by 3 positions, flat
     * @param means   feature key ({@link #featureKey}) → mean weight of the region modifiers; absent keys 0
     */
    public PopulationSampler(TargetLibrary library, double[] base, Map<String, Double> means) {
        this.library = library;
        this.base = base.clone();
        this.means = Map.copyOf(means);
    }

    /** The bundled mean weights (feature key → weight). */
    public static Map<String, Double> embeddedMeans() {
        try (InputStream in = EmbeddedData.open(MEANS_RESOURCE)) {
            JsonNode w = new ObjectMapper().readTree(in).path("means");
            Map<String, Double> m = new HashMap<>();
            for (Map.Entry<String, JsonNode> e : w.properties()) m.put(e.getKey(), e.getValue().doubleValue());
            return m;
        } catch (IOException e) {
            throw new UncheckedIOException(MEANS_RESOURCE + ": " + e.getMessage(), e);
        }
    }

    /** The key a modifier's weight is drawn under: its name, without the l-/r- of a sided one (both sides share it). */
    public static String featureKey(Modifier m) {
        return m.side() == 'm' ? m.name() : m.name().substring(2);
    }

    /** The faces of a population, each a fresh #V by 3 array. */
    public List<double[]> sample(Config config) {
        config.checkValidity();
        SplittableRandom rng = new SplittableRandom(config.seed());
        List<double[]> out = new ArrayList<>(config.count());
        for (int i = 0; i < config.count(); i++) out.add(face(rng, config));
        return out;
    }

    /**
     * The faces of a population with their pose removed: each rigidly aligned to the reference on the
     * vertices of all face regions ({@link RigidAlignment}).
     */
    public List<double[]> sampleAligned(Config config, ReferenceModel reference) {
        List<double[]> faces = sample(config);
        int[] face = Arrays.stream(FaceRegion.values()).flatMapToInt(r -> IntStream.of(reference.region(r))).toArray();
        double[] ref = reference.mesh().positions();
        for (double[] f : faces) RigidAlignment.alignInPlace(f, ref, face);
        return faces;
    }

    private double[] face(SplittableRandom rng, Config c) {
        double[] p = base.clone();
        int ne = TargetLibrary.ETHNICITIES.size();
        double[] w = new double[ne];
        double sum = 0;
        for (int e = 0; e < ne; e++) {
            w[e] = -Math.log(1 - rng.nextDouble());
            sum += w[e];
        }
        double g = rng.nextDouble();
        for (int e = 0; e < ne; e++) {
            library.femaleMacros().get(e).addTo(p, w[e] / sum * (1 - g));
            library.maleMacros().get(e).addTo(p, w[e] / sum * g);
        }
        Map<String, Double> shared = new HashMap<>();
        for (Modifier m : library.modifiers()) {
            if (!m.isPair()) {
                if (rng.nextDouble() < c.shapeChance()) m.apply(p, rng.nextDouble() * c.shapeMax());
                continue;
            }
            double weight;
            double mean = means.getOrDefault(featureKey(m), 0.0);
            if (m.side() == 'm') {
                weight = mean + c.sigma() * gaussian(rng);
            } else {
                double common = shared.computeIfAbsent(featureKey(m), k -> mean + c.sigma() * gaussian(rng));
                weight = common + c.asymmetry() * c.sigma() * gaussian(rng);
            }
            m.apply(p, weight);
        }
        for (MorphTarget u : library.faceUnits()) {
            if (rng.nextDouble() < 0.5) u.addTo(p, Math.min(1, Math.abs(c.unitSigma() * gaussian(rng))));
        }
        return p;
    }

    private static double gaussian(SplittableRandom rng) {
        double u = 1 - rng.nextDouble(), v = rng.nextDouble();
        return Math.sqrt(-2 * Math.log(u)) * Math.cos(2 * Math.PI * v);
    }
}
