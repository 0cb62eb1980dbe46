package org.facefit.anthropometry;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;
import java.util.Locale;

/**
 * The anthropometry of one face: every measurement and proportion of a {@link ConstraintSet} with
 * the measured value, the norm and the z-score, as JSON or as a text table.
 */
public record AnthropometryReport(ConstraintSet set, double mmPerUnit, List<MeasuredValue> measurements,
                                  List<ProportionValue> proportions) {
    /**
     * A measured value.
     *
     * @param value   in the measurement's unit (mm or deg); NaN when missing
     * @param along   the component along the measurement's axis (mm), NaN when it has none
     * @param z       (value − mean) / SD, NaN without an SD
     * @param missing why the value could not be measured, or null
     */
    public record MeasuredValue(Measurement measurement, double value, double along, double z, String missing) {
        static MeasuredValue missing(Measurement m, String why) {
            return new MeasuredValue(m, Double.NaN, Double.NaN, Double.NaN, why);
        }
    }

    /**
     * A measured proportion.
     *
     * @param sd          the SD used for z: tabulated, or estimated (see {@link FaceMeasurer})
     * @param sdEstimated whether {@code sd} is the delta-method estimate
     * @param missing     why it could not be measured, or null
     */
    public record ProportionValue(Proportion proportion, double value, double sd, boolean sdEstimated, double z, String missing) {
    }

    public AnthropometryReport {
        measurements = List.copyOf(measurements);
        proportions = List.copyOf(proportions);
    }

    /** The share of measured values (measurements and proportions with a z-score) with |z| ≤ limit. */
    public double fractionWithin(double limit) {
        int n = 0, in = 0;
        for (MeasuredValue m : measurements) {
            if (!Double.isNaN(m.z())) {
                n++;
                if (Math.abs(m.z()) <= limit) in++;
            }
        }
        for (ProportionValue p : proportions) {
            if (!Double.isNaN(p.z())) {
                n++;
                if (Math.abs(p.z()) <= limit) in++;
            }
        }
        return n == 0 ? Double.NaN : (double) in / n;
    }

    /** The report as a JSON tree (NaN written as null). */
    public ObjectNode toJson(ObjectMapper mapper) {
        ObjectNode root = mapper.createObjectNode();
        root.put("source", set.source().id());
        root.put("sourceDescription", set.source().description());
        root.put("sex", set.sex());
        root.put("mmPerUnit", mmPerUnit);
        ArrayNode ms = root.putArray("measurements");
        for (MeasuredValue m : measurements) {
            ObjectNode o = ms.addObject();
            Measurement d = m.measurement();
            o.put("id", d.id());
            o.put("landmarks", String.join(" ", d.landmarks()));
            o.put("kind", d.kind().name().toLowerCase(Locale.ROOT));
            o.put("unit", d.unit());
            put(o, "value", m.value());
            put(o, "alongAxis", m.along());
            o.put("mean", d.mean());
            put(o, "sd", d.sd());
            put(o, "z", m.z());
            if (m.missing() != null) o.put("missing", m.missing());
        }
        ArrayNode ps = root.putArray("proportions");
        for (ProportionValue p : proportions) {
            ObjectNode o = ps.addObject();
            Proportion d = p.proportion();
            o.put("id", d.id());
            o.put("ratio", d.numerator() + " / " + d.denominator());
            put(o, "value", p.value());
            o.put("mean", d.mean());
            put(o, "sd", p.sd());
            o.put("sdEstimated", p.sdEstimated());
            put(o, "z", p.z());
            if (p.missing() != null) o.put("missing", p.missing());
        }
        put(root, "fractionWithin2Sd", fractionWithin(2));
        return root;
    }

    /** The report as an aligned text table. */
    public String toTable() {
        StringBuilder sb = new StringBuilder();
        sb.append("norms: ").append(set.source().description()).append(", sex ").append(set.sex()).append('\n');
        sb.append(String.format(Locale.ROOT, "%-34s %-26s %9s %9s %7s %7s%n", "measurement", "landmarks", "value", "mean", "sd", "z"));
        for (MeasuredValue m : measurements) {
            Measurement d = m.measurement();
            sb.append(String.format(Locale.ROOT, "%-34s %-26s %9s %9.2f %7s %7s%s%n", d.id() + " (" + d.unit() + ")",
                    String.join(" ", d.landmarks()), num(m.value(), 2), d.mean(), num(d.sd(), 2), num(m.z(), 2),
                    m.missing() != null ? "  (" + m.missing() + ")" : ""));
        }
        sb.append(String.format(Locale.ROOT, "%-34s %-26s %9s %9s %7s %7s%n", "proportion", "ratio", "value", "mean", "sd", "z"));
        for (ProportionValue p : proportions) {
            Proportion d = p.proportion();
            sb.append(String.format(Locale.ROOT, "%-34s %-26s %9s %9.3f %7s %7s%s%n", d.id(), d.numerator() + " / " + d.denominator(),
                    num(p.value(), 3), d.mean(), num(p.sd(), 3) + (p.sdEstimated() ? "*" : ""), num(p.z(), 2),
                    p.missing() != null ? "  (" + p.missing() + ")" : ""));
        }
        sb.append(String.format(Locale.ROOT, "within ±2 SD: %s of the values with an SD (* = SD estimated, independent measurements)%n",
                Double.isNaN(fractionWithin(2)) ? "-" : String.format(Locale.ROOT, "%.0f %%", 100 * fractionWithin(2))));
        return sb.toString();
    }

    private static String num(double v, int digits) {
        return Double.isNaN(v) ? "-" : String.format(Locale.ROOT, "%." + digits + "f", v);
    }

    private static void put(ObjectNode o, String key, double v) {
        if (Double.isNaN(v) || Double.isInfinite(v)) o.putNull(key);
        else o.put(key, v);
    }
}
