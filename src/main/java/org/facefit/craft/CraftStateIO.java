package org.facefit.craft;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import org.facefit.facespace.ContourCurve;

/**
 * The crafted face as JSON, for the project file and the {@code craft} command:
 * <pre>   {"format": "facefit-craft", "version": 1, "vertexCount": N, "positions": [x0, y0, z0, …],
 *     "gestures": [{"curve": "NOSE", "point": 9, "vertex": 297, "mode": "global", "pull": [dx, dy, dz]}, …]}</pre>
 * (a pull anywhere has no curve and point). Positions are written with Java's shortest round-trip
 * decimal form, so a saved face reads back bit for bit.
 */
public final class CraftStateIO {
    public static final String FORMAT = "facefit-craft";
    public static final int VERSION = 1;

    private CraftStateIO() {
    }

    /** The state as a JSON object. */
    public static ObjectNode toJson(CraftState s, ObjectMapper mapper) {
        ObjectNode root = mapper.createObjectNode();
        root.put("format", FORMAT);
        root.put("version", VERSION);
        double[] p = s.positions();
        root.put("vertexCount", p.length / 3);
        ArrayNode pos = root.putArray("positions");
        for (double v : p) pos.add(v);
        ArrayNode gs = root.putArray("gestures");
        for (CraftGesture g : s.gestures()) {
            ObjectNode o = gs.addObject();
            if (g.handle().onCurve()) {
                o.put("curve", g.handle().curve().name());
                o.put("point", g.handle().curveIndex());
            }
            o.put("vertex", g.handle().vertex());
            o.put("mode", g.mode().id());
            ArrayNode d = o.putArray("pull");
            for (double v : g.pull()) d.add(v);
        }
        return root;
    }

    /**
     * Reads a state; {@code name} prefixes every message.
     *
     * @param vertexCount the face's vertex count, which the state must match
     */
    public static CraftState fromJson(JsonNode root, String name, int vertexCount) throws IOException {
        if (root == null || !FORMAT.equals(root.path("format").asText())) throw new IOException(name + ": not a " + FORMAT + " section");
        if (root.path("version").asInt() != VERSION) throw new IOException(name + ": unsupported craft version " + root.path("version"));
        JsonNode pos = root.path("positions");
        if (!pos.isArray() || pos.size() != 3 * vertexCount) throw new IOException(name + ": craft positions have " + pos.size()
                + " numbers, the face needs " + 3 * vertexCount);
        double[] p = new double[pos.size()];
        for (int i = 0; i < p.length; i++) {
            if (!pos.get(i).isNumber() || !Double.isFinite(pos.get(i).doubleValue())) throw new IOException(name + ": craft position " + i
                    + " is not a finite number");
            p[i] = pos.get(i).doubleValue();
        }
        List<CraftGesture> gs = new ArrayList<>();
        int k = 0;
        for (JsonNode g : root.path("gestures")) {
            k++;
            try {
                int v = g.path("vertex").asInt(-1);
                if (v < 0 || v >= vertexCount) throw new IOException("vertex " + g.path("vertex") + " out of range");
                PullHandle h = g.has("curve")
                        ? PullHandle.curvePoint(ContourCurve.valueOf(g.get("curve").asText()), g.path("point").asInt(), v)
                        : PullHandle.anywhere(v);
                JsonNode d = g.path("pull");
                if (d.size() != 3) throw new IOException("pull must have 3 numbers");
                gs.add(new CraftGesture(h, PullMode.parse(g.path("mode").asText()), new double[] {d.get(0).asDouble(), d.get(1).asDouble(),
                        d.get(2).asDouble()}));
            } catch (IllegalArgumentException | IOException e) {
                throw new IOException(name + ": craft gesture " + k + ": " + e.getMessage());
            }
        }
        return new CraftState(p, gs);
    }
}
