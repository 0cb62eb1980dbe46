package org.facefit.anthropometry;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Measures a face against a {@link ConstraintSet}: every measurement from the landmark positions,
 * every proportion as the ratio of two measured values, each with its z-score (value − norm) / SD.
 *
 * <p>Linear measurements are straight 3D distances, as both the 3D photogrammetry norms and caliper
 * norms are; the component along the measurement's axis is reported beside it. A depth with two
 * {@code to} landmarks is the distance from {@code from} to the line through them; an angle with two
 * is the angle at the first of them; an angle with one is the inclination of from→to to the
 * horizontal in the frontal (x, y) plane. Proportions have no tabulated SD: their z-score uses the
 * first-order (delta-method) SD of a ratio of independent measurements,
 * sd(a/b) ≈ (a/b)·√((sd_a/a)² + (sd_b/b)²), marked as estimated.
 *
 * <p>Calling order: 1. construct with the set and the mesh unit (mm per unit: 100 for the
 * decimetre head) 2. {@link #measure} any number of faces.
 */
public final class FaceMeasurer {
    private final ConstraintSet set;
    private final double mmPerUnit;

    public FaceMeasurer(ConstraintSet set, double mmPerUnit) {
        if (!(mmPerUnit > 0)) throw new IllegalArgumentException("mm per unit must be positive, got " + mmPerUnit);
        this.set = set;
        this.mmPerUnit = mmPerUnit;
    }

    public ConstraintSet set() { return set; }

    /**
     * Measures one face.
     *
     * @param positions #V by 3 vertex positions, flat
     * @param landmarks landmark code → vertex id; a measurement whose landmark is absent is reported as missing
     */
    public AnthropometryReport measure(double[] positions, Map<String, Integer> landmarks) {
        List<AnthropometryReport.MeasuredValue> ms = new ArrayList<>();
        Map<String, AnthropometryReport.MeasuredValue> byId = new HashMap<>();
        for (Measurement m : set.measurements()) {
            AnthropometryReport.MeasuredValue v = measureOne(m, positions, landmarks);
            ms.add(v);
            byId.putIfAbsent(m.id(), v);
        }
        List<AnthropometryReport.ProportionValue> ps = new ArrayList<>();
        for (Proportion p : set.proportions()) {
            AnthropometryReport.MeasuredValue a = byId.get(p.numerator()), b = byId.get(p.denominator());
            ps.add(proportion(p, a, b));
        }
        return new AnthropometryReport(set, mmPerUnit, ms, ps);
    }

    private AnthropometryReport.MeasuredValue measureOne(Measurement m, double[] pos, Map<String, Integer> lm) {
        List<String> codes = m.landmarks();
        double[][] p = new double[codes.size()][];
        for (int i = 0; i < p.length; i++) {
            Integer v = lm.get(codes.get(i));
            if (v == null) return AnthropometryReport.MeasuredValue.missing(m, "no landmark " + codes.get(i));
            if (v < 0 || 3 * v + 2 >= pos.length) return AnthropometryReport.MeasuredValue.missing(m, "landmark " + codes.get(i)
                    + " is vertex " + v + ", outside the mesh");
            p[i] = new double[] {pos[3 * v] * mmPerUnit, pos[3 * v + 1] * mmPerUnit, pos[3 * v + 2] * mmPerUnit};
            for (double c : p[i]) {
                if (!Double.isFinite(c)) return AnthropometryReport.MeasuredValue.missing(m, "landmark " + codes.get(i)
                        + " has a non-finite coordinate");
            }
        }
        double value;
        double along = Double.NaN;
        if (m.kind() == Measurement.Kind.ANGLE) {
            value = p.length == 3 ? angleAt(p[1], p[0], p[2]) : inclination(p[0], p[1]);
        } else if (p.length == 3) {
            value = distanceToLine(p[0], p[1], p[2]);
        } else {
            value = distance(p[0], p[1]);
            int axis = m.kind().axis();
            if (axis >= 0) along = Math.abs(p[1][axis] - p[0][axis]);
        }
        double z = m.hasSd() ? (value - m.mean()) / m.sd() : Double.NaN;
        return new AnthropometryReport.MeasuredValue(m, value, along, z, null);
    }

    private static AnthropometryReport.ProportionValue proportion(Proportion p, AnthropometryReport.MeasuredValue a,
                                                                   AnthropometryReport.MeasuredValue b) {
        if (a == null || b == null || a.missing() != null || b.missing() != null) {
            String why = a == null || b == null ? "measurement not in the set" : a.missing() != null ? a.missing() : b.missing();
            return new AnthropometryReport.ProportionValue(p, Double.NaN, Double.NaN, false, Double.NaN, why);
        }
        double r = a.value() / b.value();
        double sd = p.sd();
        boolean estimated = false;
        if (Double.isNaN(sd) && a.measurement().hasSd() && b.measurement().hasSd()) {
            double ca = a.measurement().sd() / a.measurement().mean(), cb = b.measurement().sd() / b.measurement().mean();
            sd = p.mean() * Math.sqrt(ca * ca + cb * cb);
            estimated = true;
        }
        double z = Double.isNaN(sd) ? Double.NaN : (r - p.mean()) / sd;
        return new AnthropometryReport.ProportionValue(p, r, sd, estimated, z, null);
    }

    static double distance(double[] a, double[] b) {
        double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** Distance of p from the line through a and b. */
    static double distanceToLine(double[] p, double[] a, double[] b) {
        double[] d = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        double[] w = {p[0] - a[0], p[1] - a[1], p[2] - a[2]};
        double cx = d[1] * w[2] - d[2] * w[1], cy = d[2] * w[0] - d[0] * w[2], cz = d[0] * w[1] - d[1] * w[0];
        return Math.sqrt(cx * cx + cy * cy + cz * cz) / Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    }

    /** The angle at vertex v between the rays to a and b, in degrees. */
    static double angleAt(double[] v, double[] a, double[] b) {
        double[] u = {a[0] - v[0], a[1] - v[1], a[2] - v[2]};
        double[] w = {b[0] - v[0], b[1] - v[1], b[2] - v[2]};
        double dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
        double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
        return Math.toDegrees(Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), dot));
    }

    /** The inclination of a→b to the horizontal in the frontal plane, in degrees, positive when b is higher. */
    static double inclination(double[] a, double[] b) {
        return Math.toDegrees(Math.atan2(b[1] - a[1], Math.abs(b[0] - a[0])));
    }
}
