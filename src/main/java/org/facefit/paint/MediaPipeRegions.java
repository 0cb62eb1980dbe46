package org.facefit.paint;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.data.EmbeddedData;

/**
 * The index lists of MediaPipe FaceMesh's 468 points by region (lips, eye rings, brows, silhouette, …), as bundled
 * in {@value EmbeddedData#MEDIAPIPE_REGIONS} (taken as data from @vladmandic/human, MIT; its PROVENANCE.md).
 */
public final class MediaPipeRegions {
    private static MediaPipeRegions embedded;
    private final Map<String, int[]> lists;

    private MediaPipeRegions(Map<String, int[]> lists) {
        this.lists = lists;
    }

    /** The bundled lists (read once). */
    public static synchronized MediaPipeRegions embedded() {
        if (embedded == null) {
            try (InputStream in = EmbeddedData.open(EmbeddedData.MEDIAPIPE_REGIONS)) {
                JsonNode root = new ObjectMapper().readTree(in).path("meshAnnotations");
                Map<String, int[]> m = new LinkedHashMap<>();
                for (Map.Entry<String, JsonNode> e : root.properties()) {
                    int[] ids = new int[e.getValue().size()];
                    for (int i = 0; i < ids.length; i++) ids[i] = e.getValue().get(i).intValue();
                    m.put(e.getKey(), ids);
                }
                embedded = new MediaPipeRegions(m);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return embedded;
    }

    /** A list by its name (for instance {@code silhouette}, {@code leftEyebrowUpper}); a copy. */
    public int[] get(String name) {
        int[] ids = lists.get(name);
        if (ids == null) throw new IllegalArgumentException("no MediaPipe region list '" + name + "'");
        return ids.clone();
    }

    /** Two lists joined, the second reversed: the closed outline of a band between two chains. */
    public int[] ring(String first, String secondReversed) {
        int[] a = get(first), b = get(secondReversed);
        int[] out = new int[a.length + b.length];
        System.arraycopy(a, 0, out, 0, a.length);
        for (int i = 0; i < b.length; i++) out[a.length + i] = b[b.length - 1 - i];
        return out;
    }
}
