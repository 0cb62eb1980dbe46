package org.facefit.paint;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import org.facefit.landmarks.FaceLandmarks;

/**
 * Reads a photo's 478 MediaPipe landmarks from JSON: either a bare {@code landmarks_xyz} array of [x, y, z] rows
 * (the bundled {@code *.mediapipe478.json}) or the {@code face.landmarks_xyz} of {@code ./facefit landmarks}'s output.
 */
public final class LandmarkFile {
    private LandmarkFile() {
    }

    /**
     * @return x, y, z interleaved, 478 points
     * @throws IOException one line naming the file and the problem
     */
    public static double[] read(InputStream in, String name) throws IOException {
        JsonNode root;
        try {
            root = new ObjectMapper().readTree(in);
        } catch (com.fasterxml.jackson.core.JacksonException e) {
            throw new IOException(name + ": not JSON (" + e.getOriginalMessage() + ")");
        }
        JsonNode rows = root.path("landmarks_xyz");
        if (rows.isMissingNode()) rows = root.path("face").path("landmarks_xyz");
        if (!rows.isArray()) throw new IOException(name + ": no landmarks_xyz array (no face in the landmark file?)");
        if (rows.size() != FaceLandmarks.POINTS) {
            throw new IOException(name + ": " + rows.size() + " landmarks, expected " + FaceLandmarks.POINTS);
        }
        double[] xyz = new double[3 * rows.size()];
        for (int i = 0; i < rows.size(); i++) {
            JsonNode r = rows.get(i);
            for (int c = 0; c < 3; c++) {
                JsonNode v = r.get(c);
                if (v == null || !v.isNumber() || !Double.isFinite(v.doubleValue())) {
                    throw new IOException(name + ": landmark " + i + " is not three finite numbers");
                }
                xyz[3 * i + c] = v.doubleValue();
            }
        }
        return xyz;
    }
}
