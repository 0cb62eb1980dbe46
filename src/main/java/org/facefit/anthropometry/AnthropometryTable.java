package org.facefit.anthropometry;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.facefit.data.EmbeddedData;

/**
 * The facial anthropometry table bundled with FaceFit (resources {@value #DIR}, see PROVENANCE.md
 * there): 64 Farkas landmark definitions, measurements with norms (mean, SD where the source has
 * one, per sex) and proportion indices (ratios of two measurements of one source and sex). The
 * paper's §2 builds its "facial anthropometry proportion table" from Farkas 1994; {@link #constraintSet}
 * picks the rows of one source and sex.
 */
public final class AnthropometryTable {
    public static final String DIR = "/org/facefit/data/anthropometry/";
    /** The known sources, default first. */
    public static final List<SourceSet> SOURCES = List.of(SourceSet.WEINBERG_2016, SourceSet.FARKAS_NAW_WOMEN, SourceSet.FARKAS_1994);

    private final Map<String, LandmarkDefinition> landmarks;
    private final List<Measurement> measurements;
    private final List<Proportion> proportions;

    AnthropometryTable(Map<String, LandmarkDefinition> landmarks, List<Measurement> measurements, List<Proportion> proportions) {
        this.landmarks = landmarks;
        this.measurements = List.copyOf(measurements);
        this.proportions = List.copyOf(proportions);
    }

    /** The bundled table. */
    public static AnthropometryTable embedded() {
        try (InputStream l = EmbeddedData.open(DIR + "landmarks.csv");
             InputStream m = EmbeddedData.open(DIR + "measurements.csv");
             InputStream p = EmbeddedData.open(DIR + "proportions.csv")) {
            return read(l, m, p);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Reads the three tables (landmarks.csv, measurements.csv, proportions.csv). */
    public static AnthropometryTable read(InputStream landmarkCsv, InputStream measurementCsv,
            InputStream proportionCsv) throws IOException {
        Map<String, LandmarkDefinition> lm = new LinkedHashMap<>();
        for (Map<String, String> r : Csv.read(landmarkCsv, "landmarks.csv")) {
            lm.put(r.get("code"), new LandmarkDefinition(r.get("code"), r.get("name"), r.get("description")));
        }
        List<Measurement> ms = new ArrayList<>();
        int row = 1;
        for (Map<String, String> r : Csv.read(measurementCsv, "measurements.csv")) {
            row++;
            List<String> to = Arrays.asList(r.get("to").split("\\|"));
            Measurement m = new Measurement(r.get("id"), r.get("from"), to, kind(r.get("kind"), row),
                    r.get("sex"), number(r.get("mean"), "measurements.csv", row), optional(r.get("sd"), "measurements.csv", row),
                    r.get("unit"), r.get("source"));
            for (String code : m.landmarks()) {
                if (!lm.containsKey(code)) throw new IOException("measurements.csv: row " + row + " uses unknown landmark " + code);
            }
            ms.add(m);
        }
        List<Proportion> ps = new ArrayList<>();
        row = 1;
        for (Map<String, String> r : Csv.read(proportionCsv, "proportions.csv")) {
            row++;
            ps.add(new Proportion(r.get("id"), r.get("numerator"), r.get("denominator"), r.get("sex"),
                    number(r.get("mean"), "proportions.csv", row), optional(r.get("sd"), "proportions.csv", row), r.get("source")));
        }
        return new AnthropometryTable(lm, ms, ps);
    }

    /** Landmark code → definition, in table order. */
    public Map<String, LandmarkDefinition> landmarks() { return landmarks; }

    public List<Measurement> measurements() { return measurements; }

    public List<Proportion> proportions() { return proportions; }

    /** The source with this id; throws with the list of known ids otherwise. */
    public static SourceSet source(String id) {
        for (SourceSet s : SOURCES) if (s.id().equals(id)) return s;
        throw new IllegalArgumentException("unknown norm source '" + id + "' (known: "
                + String.join(", ", SOURCES.stream().map(SourceSet::id).toList()) + ")");
    }

    /**
     * The rows of one source and sex. A proportion is kept only when both its measurements are in
     * the set, so that every proportion can be measured with the set's own definitions.
     */
    public ConstraintSet constraintSet(SourceSet source, String sex) {
        List<Measurement> ms = measurements.stream().filter(m -> source.ownsMeasurement(m.source()) && m.sex().equals(sex)).toList();
        if (ms.isEmpty()) throw new IllegalArgumentException("no " + source.id() + " norms for sex " + sex);
        List<String> ids = ms.stream().map(Measurement::id).toList();
        List<Proportion> ps = proportions.stream()
                .filter(p -> source.ownsProportion(p.source()) && p.sex().equals(sex))
                .filter(p -> ids.contains(p.numerator()) && ids.contains(p.denominator()))
                .toList();
        return new ConstraintSet(source, sex, ms, ps);
    }

    private static Measurement.Kind kind(String s, int row) throws IOException {
        try {
            return Measurement.Kind.valueOf(s.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IOException("measurements.csv: row " + row + " has unknown kind '" + s + "'");
        }
    }

    private static double number(String s, String file, int row) throws IOException {
        try {
            return Double.parseDouble(s);
        } catch (NumberFormatException e) {
            throw new IOException(file + ": row " + row + " has a bad number '" + s + "'");
        }
    }

    private static double optional(String s, String file, int row) throws IOException {
        return s == null || s.isBlank() ? Double.NaN : number(s, file, row);
    }
}
