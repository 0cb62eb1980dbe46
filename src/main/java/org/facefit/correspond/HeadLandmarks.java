package org.facefit.correspond;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.facefit.data.EmbeddedData;

/**
 * The checked landmarks of the embedded generic head ({@value #RESOURCE}, described in
 * docs/landmarks.md): named Farkas landmarks as vertex ids ({@code en_l}, {@code prn}, …; {@code _l}
 * and {@code _r} are the character's left (+x) and right) and closed vertex loops for the mouth
 * opening, both eye openings and the face border.
 */
public final class HeadLandmarks {
    public static final String RESOURCE = "/org/facefit/data/head/landmarks.json";

    private final Map<String, Integer> landmarks;
    private final EnumMap<FeatureContour.Name, int[]> contours;

    private HeadLandmarks(Map<String, Integer> landmarks, EnumMap<FeatureContour.Name, int[]> contours) {
        this.landmarks = Collections.unmodifiableMap(landmarks);
        this.contours = contours;
    }

    /** The landmarks bundled with the embedded head. */
    public static HeadLandmarks embedded() {
        try (InputStream in = EmbeddedData.open(RESOURCE)) {
            JsonNode root = new ObjectMapper().readTree(in);
            Map<String, Integer> lm = new LinkedHashMap<>();
            for (Map.Entry<String, JsonNode> e : root.get("landmarks").properties()) {
                lm.put(e.getKey(), e.getValue().intValue());
            }
            EnumMap<FeatureContour.Name, int[]> cs = new EnumMap<>(FeatureContour.Name.class);
            for (Map.Entry<String, JsonNode> e : root.get("contours").properties()) {
                JsonNode vs = e.getValue().get("vertices");
                int[] a = new int[vs.size()];
                for (int i = 0; i < a.length; i++) a[i] = vs.get(i).intValue();
                cs.put(FeatureContour.Name.valueOf(e.getKey()), a);
            }
            return new HeadLandmarks(lm, cs);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Landmark name → vertex id, in file order. */
    public Map<String, Integer> all() { return landmarks; }

    /** The vertex of a landmark; throws if the name is unknown. */
    public int vertex(String name) {
        Integer v = landmarks.get(name);
        if (v == null) throw new IllegalArgumentException("no landmark \"" + name + "\" (known: "
                + String.join(", ", landmarks.keySet()) + ")");
        return v;
    }

    /** The closed vertex loop of a contour (a copy), if the file has one. */
    public Optional<int[]> contour(FeatureContour.Name name) {
        int[] c = contours.get(name);
        return c == null ? Optional.empty() : Optional.of(c.clone());
    }
}
