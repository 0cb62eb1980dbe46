package org.facefit.craft.script;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.facefit.craft.CraftFace;
import org.facefit.craft.PullMode;
import org.facefit.facespace.ContourCurve;

/**
 * Reads a craft script (docs/craft.md) and checks it against the face it will be applied to. Every
 * problem is one line "file:line:column: what is wrong" (the position of the pull, or of the JSON
 * error): an unknown curve or mode, a curve point or vertex out of range, a non-finite or missing
 * displacement, an unknown key.
 */
public final class CraftScriptReader {
    private static final ObjectMapper MAPPER = JsonMapper.builder().enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS).build();
    /** Largest displacement of one pull, mm (a pull beyond it is a typo, not a face). */
    public static final double MAX_MOVE_MM = 100;

    private CraftScriptReader() {
    }

    /** Parses {@code text} (named {@code name} in messages) for {@code face}. */
    public static CraftScript read(String text, String name, CraftFace face) throws CraftScriptException {
        try (JsonParser p = MAPPER.createParser(text)) {
            if (p.nextToken() != JsonToken.START_OBJECT) throw new CraftScriptException(at(name, p.currentTokenLocation())
                    + ": a craft script is a JSON object with a \"pulls\" array");
            PullMode mode = PullMode.GLOBAL;
            int steps = CraftScript.DEFAULT_STEPS;
            boolean fae = true, sawFormat = false;
            List<ScriptPull> pulls = null;
            while (p.nextToken() == JsonToken.FIELD_NAME) {
                String key = p.currentName();
                JsonToken t = p.nextToken();
                String where = at(name, p.currentTokenLocation());
                switch (key) {
                    case "format" -> {
                        if (!CraftScript.FORMAT.equals(p.getValueAsString())) throw new CraftScriptException(where + ": format must be \""
                                + CraftScript.FORMAT + "\"");
                        sawFormat = true;
                    }
                    case "version" -> {
                        if (t != JsonToken.VALUE_NUMBER_INT || p.getIntValue() != CraftScript.VERSION) throw new CraftScriptException(where
                                + ": unsupported version " + p.getText() + " (this FaceFit reads version " + CraftScript.VERSION + ")");
                    }
                    case "mode" -> mode = mode(p.getValueAsString(), where);
                    case "steps" -> {
                        if (t != JsonToken.VALUE_NUMBER_INT || p.getIntValue() < 1 || p.getIntValue() > 100) throw new CraftScriptException(
                                where + ": steps must be a whole number from 1 to 100, got " + p.getText());
                        steps = p.getIntValue();
                    }
                    case "fae" -> {
                        if (!t.isBoolean()) throw new CraftScriptException(where + ": fae must be true or false, got " + p.getText());
                        fae = p.getBooleanValue();
                    }
                    case "comment" -> p.skipChildren();
                    case "pulls" -> pulls = pulls(p, name, face);
                    default -> throw new CraftScriptException(where + ": unknown key \"" + key
                            + "\" (known: format, version, mode, steps, fae, comment, pulls)");
                }
            }
            if (!sawFormat) throw new CraftScriptException(name + ": no \"format\": \"" + CraftScript.FORMAT + "\"");
            if (pulls == null) throw new CraftScriptException(name + ": no \"pulls\" array");
            return new CraftScript(name, mode, steps, fae, pulls);
        } catch (JsonProcessingException e) {
            throw new CraftScriptException(at(name, e.getLocation()) + ": not valid JSON: "
                    + e.getOriginalMessage().lines().findFirst().orElse("").replaceAll(" \\(for [A-Za-z]+ starting at .*$", ""));
        } catch (IOException e) {
            throw new CraftScriptException(name + ": " + e.getMessage());
        }
    }

    private static List<ScriptPull> pulls(JsonParser p, String name, CraftFace face) throws IOException, CraftScriptException {
        if (p.currentToken() != JsonToken.START_ARRAY) throw new CraftScriptException(at(name, p.currentTokenLocation())
                + ": \"pulls\" must be an array");
        List<ScriptPull> out = new ArrayList<>();
        while (p.nextToken() != JsonToken.END_ARRAY) {
            String where = at(name, p.currentTokenLocation()) + ": pull " + (out.size() + 1);
            JsonNode n = MAPPER.readTree(p);
            out.add(pull(n, where, face));
        }
        return out;
    }

    private static ScriptPull pull(JsonNode n, String where, CraftFace face) throws CraftScriptException {
        if (!n.isObject()) throw new CraftScriptException(where + ": a pull is an object with \"curve\" and \"point\", or \"vertex\"");
        for (Map.Entry<String, JsonNode> e : n.properties()) {
            if (!List.of("curve", "point", "vertex", "move_mm", "mode", "comment").contains(e.getKey())) {
                throw new CraftScriptException(where + ": unknown key \"" + e.getKey()
                        + "\" (known: curve, point, vertex, move_mm, mode, comment)");
            }
        }
        ContourCurve curve = null;
        int point = -1, vertex = -1;
        if (n.has("curve") == n.has("vertex")) {
            throw new CraftScriptException(where + ": give either \"curve\" (with \"point\") or \"vertex\"");
        }
        if (n.has("curve")) {
            String c = n.get("curve").asText();
            try {
                curve = ContourCurve.valueOf(c.trim().toUpperCase(java.util.Locale.ROOT).replace('-', '_'));
            } catch (IllegalArgumentException e) {
                throw new CraftScriptException(where + ": unknown curve \"" + c + "\" (known: "
                        + String.join(", ", java.util.Arrays.stream(ContourCurve.values()).map(Enum::name).toList()) + ")");
            }
            int len = face.curves().get(curve).length;
            JsonNode pt = n.get("point");
            if (pt == null || !pt.canConvertToInt() || !pt.isIntegralNumber() || pt.intValue() < 0 || pt.intValue() >= len) {
                throw new CraftScriptException(where + ": curve " + curve + " has points 0.." + (len - 1) + ", \"point\" is "
                        + (pt == null ? "missing" : pt.toString()));
            }
            point = pt.intValue();
        } else {
            JsonNode v = n.get("vertex");
            int nv = face.mesh().vertexCount();
            if (!v.isIntegralNumber() || !v.canConvertToInt() || v.intValue() < 0 || v.intValue() >= nv) {
                throw new CraftScriptException(where + ": vertex " + v + " is out of range (the face has vertices 0.." + (nv - 1) + ")");
            }
            vertex = v.intValue();
        }
        JsonNode m = n.get("move_mm");
        if (m == null || !m.isArray() || m.size() != 3) {
            throw new CraftScriptException(where + ": \"move_mm\" must be [x, y, z] in millimetres");
        }
        double[] move = new double[3];
        for (int i = 0; i < 3; i++) {
            JsonNode c = m.get(i);
            if (!c.isNumber()) throw new CraftScriptException(where + ": move_mm[" + i + "] is not a number: " + c);
            move[i] = c.doubleValue();
            if (!Double.isFinite(move[i])) throw new CraftScriptException(where + ": move_mm[" + i + "] is " + c.asText()
                    + ", not a finite number");
        }
        double len = Math.sqrt(move[0] * move[0] + move[1] * move[1] + move[2] * move[2]);
        if (len > MAX_MOVE_MM) throw new CraftScriptException(where + ": move_mm is " + Math.round(len) + " mm long, more than "
                + (int) MAX_MOVE_MM + " mm");
        PullMode mode = n.has("mode") ? mode(n.get("mode").asText(), where) : null;
        return new ScriptPull(curve, point, vertex, move, mode, where);
    }

    private static PullMode mode(String s, String where) throws CraftScriptException {
        try {
            return PullMode.parse(s == null ? "" : s);
        } catch (IllegalArgumentException e) {
            throw new CraftScriptException(where + ": " + e.getMessage());
        }
    }

    private static String at(String name, JsonLocation l) {
        return l == null ? name : name + ":" + l.getLineNr() + ":" + l.getColumnNr();
    }
}
