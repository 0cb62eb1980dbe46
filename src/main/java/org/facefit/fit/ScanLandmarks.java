package org.facefit.fit;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.facefit.files.AtomicFiles;

import java.io.IOException;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

/**
 * The scan landmark file: named head landmarks in the scanner frame (mm), as {@code scanner-sim
 * --landmarks-out} writes and {@code fit-scan} and the scan dialog read to initialise the fit
 * ({@link HeadScanFit}). Format: {@code {"format": "facefit-scan-landmarks", "version": 1,
 * "units": "mm, scanner frame", "landmarks": {"name": [x, y, z], …}}}; a bare
 * {@code {"name": [x, y, z], …}} object is accepted too.
 */
public final class ScanLandmarks {
    /** The {@code format} field written. */
    public static final String FORMAT = "facefit-scan-landmarks";

    private ScanLandmarks() {}

    /**
     * Reads a landmark file.
     *
     * @throws IOException with the file, the line (bad JSON) or the landmark name (bad value)
     */
    public static Map<String, double[]> read(Path file) throws IOException {
        JsonNode root;
        try {
            root = new ObjectMapper().readTree(file.toFile());
        } catch (JsonProcessingException e) {
            throw new IOException(file + ": line " + e.getLocation().getLineNr() + ": " + e.getOriginalMessage());
        }
        if (root == null || !root.isObject()) throw new IOException(file + ": not a JSON object of landmarks");
        JsonNode lm = root.has("landmarks") ? root.get("landmarks") : root;
        if (!lm.isObject()) throw new IOException(file + ": \"landmarks\" must be an object of name: [x, y, z]");
        Map<String, double[]> out = new LinkedHashMap<>();
        for (Map.Entry<String, JsonNode> e : lm.properties()) {
            if (root == lm && (e.getKey().equals("format") || e.getKey().equals("version") || e.getKey().equals("units"))) continue;
            JsonNode v = e.getValue();
            if (!v.isArray() || v.size() != 3 || !v.get(0).isNumber() || !v.get(1).isNumber() || !v.get(2).isNumber()) {
                throw new IOException(file + ": landmark \"" + e.getKey() + "\" must be [x, y, z] numbers");
            }
            out.put(e.getKey(), new double[] {v.get(0).asDouble(), v.get(1).asDouble(), v.get(2).asDouble()});
        }
        return out;
    }

    /** Writes a landmark file atomically (temporary file and rename). */
    public static void write(Path file, Map<String, double[]> landmarks) throws IOException {
        ObjectMapper json = new ObjectMapper();
        ObjectNode root = json.createObjectNode();
        root.put("format", FORMAT).put("version", 1).put("units", "mm, scanner frame");
        ObjectNode lm = root.putObject("landmarks");
        for (Map.Entry<String, double[]> e : landmarks.entrySet()) {
            double[] p = e.getValue();
            lm.putArray(e.getKey()).add(p[0]).add(p[1]).add(p[2]);
        }
        AtomicFiles.write(file, json.writerWithDefaultPrettyPrinter().writeValueAsBytes(root), false);
    }
}
