package org.facefit.landmarks;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.data.EmbeddedData;

/**
 * The documented map from MediaPipe's 478 landmarks to the named points of the default project
 * ({@value #RESOURCE}; docs/landmarks-suggest.md): corner points at one landmark each (ch, en, ex),
 * lid and lip points at fixed arc-length fractions of the landmark polylines between the corners
 * (MediaPipe's inner lip and {@code …EyeUpper0}/{@code …EyeLower0} lines, the fractions those of the
 * embedded head's loops, so both sides of a correspondence are the same anatomical point), and the
 * face border at the silhouette landmarks themselves.
 */
public final class FeatureMap {
    public static final String RESOURCE = "/org/facefit/data/models/feature-map.json";
    /** Name prefix of face-border points; the MediaPipe index follows. */
    public static final String BORDER_PREFIX = "face_border_mp";

    /** How one named point is found: on {@code polyline} at {@code fraction} (a one-point polyline for a corner). */
    public record Placement(String name, int[] polyline, double fraction) {
    }

    private final List<Placement> placements;

    private FeatureMap(List<Placement> placements) {
        this.placements = List.copyOf(placements);
    }

    /** The map bundled in the jar. */
    public static FeatureMap embedded() {
        try (InputStream in = EmbeddedData.open(RESOURCE)) {
            JsonNode root = new ObjectMapper().readTree(in);
            List<Placement> out = new ArrayList<>();
            for (Map.Entry<String, JsonNode> e : root.get("corners").properties()) {
                out.add(new Placement(e.getKey(), new int[] {e.getValue().intValue()}, 0));
            }
            for (Map.Entry<String, JsonNode> e : root.get("along").properties()) {
                JsonNode poly = e.getValue().get("polyline"), fr = e.getValue().get("fractions");
                int[] p = new int[poly.size()];
                for (int i = 0; i < p.length; i++) p[i] = poly.get(i).intValue();
                for (int k = 0; k < fr.size(); k++) out.add(new Placement(e.getKey() + "_" + (k + 1), p, fr.get(k).doubleValue()));
            }
            for (JsonNode i : root.get("faceBorder")) out.add(new Placement(BORDER_PREFIX + i.intValue(), new int[] {i.intValue()}, 0));
            return new FeatureMap(out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public List<Placement> placements() { return placements; }

    /** Name prefix of the lips' outline points (the vermilion border, not an opening's rim). */
    public static final String OUTLINE_PREFIX = "lips_";

    /**
     * Whether a named point lies on the rim of one of the head's openings (the mouth's meeting line, a lid
     * margin, their corners): every point but the face border and the lips' outline.
     */
    public static boolean onOpeningRim(String name) {
        return !name.startsWith(BORDER_PREFIX) && !name.startsWith(OUTLINE_PREFIX);
    }

    /** Name → (x, y) of every placement, for 2D landmark positions {@code xy} (x, y per landmark). */
    public Map<String, double[]> place(double[] xy) {
        Map<String, double[]> out = new LinkedHashMap<>();
        for (Placement p : placements) out.put(p.name(), at(xy, p.polyline(), p.fraction()));
        return out;
    }

    /** The point at {@code t} of the polyline's arc length. */
    static double[] at(double[] xy, int[] poly, double t) {
        if (poly.length == 1) return new double[] {xy[2 * poly[0]], xy[2 * poly[0] + 1]};
        double[] cum = new double[poly.length];
        for (int i = 1; i < poly.length; i++) {
            cum[i] = cum[i - 1] + Math.hypot(xy[2 * poly[i]] - xy[2 * poly[i - 1]], xy[2 * poly[i] + 1] - xy[2 * poly[i - 1] + 1]);
        }
        double s = t * cum[poly.length - 1];
        for (int i = 1; i < poly.length; i++) {
            if (cum[i] >= s || i == poly.length - 1) {
                double seg = cum[i] - cum[i - 1], u = seg > 0 ? (s - cum[i - 1]) / seg : 0;
                int a = poly[i - 1], b = poly[i];
                return new double[] {xy[2 * a] + u * (xy[2 * b] - xy[2 * a]), xy[2 * a + 1] + u * (xy[2 * b + 1] - xy[2 * a + 1])};
            }
        }
        throw new IllegalStateException("empty polyline");
    }
}
