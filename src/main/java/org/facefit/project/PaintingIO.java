package org.facefit.project;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Base64;
import java.util.HexFormat;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Set;
import org.facefit.image.io.ImageFiles;

/**
 * The project's {@code paint} section (format version 5, docs/project-format.md): a {@link ProjectPainting} as JSON,
 * the texture embedded as base64 PNG with its size and SHA-256, so that the project file stays one file that is
 * written by one atomic rename and read back byte for byte. Every problem is one line naming its JSON path.
 */
final class PaintingIO {
    /** The texture's one encoding. */
    static final String ENCODING = "png-base64";
    private static final String AT = "$.paint";

    private PaintingIO() {
    }

    /** Thrown with the JSON path and the problem; {@link ProjectIO} adds the file. */
    static final class Bad extends Exception {
        final String path;

        Bad(String path, String problem) {
            super(problem);
            this.path = path;
        }
    }

    /** The last painting serialised and its text (a painting is immutable: its text never changes). */
    private static final java.util.concurrent.atomic.AtomicReference<Object[]> LAST = new java.util.concurrent.atomic.AtomicReference<>();

    /**
     * The section as {@code mapper} pretty-prints it one level down (every line after the first indented by two
     * spaces), as it stands in the project file; computed once per painting.
     */
    static String indentedText(ProjectPainting p, ObjectMapper mapper) throws JsonProcessingException {
        Object[] last = LAST.get();
        if (last != null && last[0] == p) return (String) last[1];
        String text = mapper.writeValueAsString(toJson(p)).replace("\n", "\n  ");
        LAST.set(new Object[] {p, text});
        return text;
    }

    static ObjectNode toJson(ProjectPainting p) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode o = f.objectNode();
        o.put("example", p.example());
        o.put("face", p.face());
        o.put("method", p.method());
        ObjectNode opts = o.putObject("options");
        for (Map.Entry<String, Object> e : p.options().entrySet()) {
            Object v = e.getValue();
            if (v instanceof Boolean b) opts.put(e.getKey(), b);
            else if (v instanceof Integer || v instanceof Long) opts.put(e.getKey(), ((Number) v).longValue());
            else if (v instanceof Number n) opts.put(e.getKey(), n.doubleValue());
            else opts.put(e.getKey(), (String) v);
        }
        o.put("vertexCount", p.vertexCount());
        ArrayNode pos = o.putArray("positions");
        for (double v : p.positions()) pos.add(v);
        ArrayNode uv = o.putArray("uv");
        for (double v : p.uv()) uv.add(v);
        ArrayNode tri = o.putArray("triangleUv");
        for (int v : p.triangleUv()) tri.add(v);
        byte[] png = p.png();
        ObjectNode t = o.putObject("texture");
        t.put("encoding", ENCODING);
        int[] size = pngSize(png);
        t.put("width", size[0]);
        t.put("height", size[1]);
        t.put("sha256", sha256(png));
        t.put("data", Base64.getEncoder().encodeToString(png));
        return o;
    }

    static ProjectPainting fromJson(JsonNode n) throws Bad {
        ObjectNode o = object(n, AT);
        allowOnly(o, AT, "example", "face", "method", "options", "vertexCount", "positions", "uv", "triangleUv", "texture");
        String example = text(o, AT, "example"), face = text(o, AT, "face"), method = text(o, AT, "method");
        if (example.isBlank()) throw new Bad(AT + ".example", "must not be empty");
        Map<String, Object> options = new LinkedHashMap<>();
        if (o.has("options")) {
            for (Map.Entry<String, JsonNode> e : object(o.get("options"), AT + ".options").properties()) {
                JsonNode v = e.getValue();
                String at = AT + ".options." + e.getKey();
                if (v.isBoolean()) options.put(e.getKey(), v.booleanValue());
                else if (v.isIntegralNumber() && v.canConvertToLong()) options.put(e.getKey(), v.longValue());
                else if (v.isNumber() && Double.isFinite(v.doubleValue())) options.put(e.getKey(), v.doubleValue());
                else if (v.isTextual()) options.put(e.getKey(), v.textValue());
                else throw new Bad(at, "expected a number, true/false or a string");
            }
        }
        JsonNode count = o.path("vertexCount");
        if (!count.canConvertToInt() || !count.isIntegralNumber() || count.intValue() < 1) {
            throw new Bad(AT + ".vertexCount", "missing or not a positive integer");
        }
        double[] positions = numbers(o, "positions");
        if (positions.length != 3 * count.intValue()) throw new Bad(AT + ".positions", positions.length + " numbers, the "
                + count.intValue() + " vertices need " + 3 * count.intValue());
        double[] uv = numbers(o, "uv");
        if (uv.length == 0 || uv.length % 2 != 0) throw new Bad(AT + ".uv", uv.length + " numbers, not a positive even count");
        int[] tri = indices(o, "triangleUv", uv.length / 2);
        byte[] png = texture(o.get("texture"));
        try {
            return new ProjectPainting(example, face, method, options, positions, uv, tri, png);
        } catch (IllegalArgumentException e) {
            throw new Bad(AT, e.getMessage());
        }
    }

    private static byte[] texture(JsonNode n) throws Bad {
        String at = AT + ".texture";
        if (n == null) throw new Bad(at, "missing field");
        ObjectNode t = object(n, at);
        allowOnly(t, at, "encoding", "width", "height", "sha256", "data");
        String enc = text(t, at, "encoding");
        if (!ENCODING.equals(enc)) throw new Bad(at + ".encoding", "unknown encoding \"" + enc + "\" (known: " + ENCODING + ")");
        int w = positive(t, at, "width"), h = positive(t, at, "height");
        byte[] png;
        try {
            png = Base64.getDecoder().decode(text(t, at, "data"));
        } catch (IllegalArgumentException e) {
            throw new Bad(at + ".data", "not base64: " + e.getMessage());
        }
        String sha = text(t, at, "sha256");
        if (!sha.equalsIgnoreCase(sha256(png))) throw new Bad(at + ".data", "SHA-256 of the " + png.length
                + " decoded bytes is " + sha256(png) + ", the file says " + sha + " (the texture was changed or cut short)");
        InterleavedU8 img;
        try {
            img = ImageFiles.read(new ByteArrayInputStream(png), "the texture");
        } catch (IOException e) {
            throw new Bad(at + ".data", e.getMessage());
        }
        if (img.width != w || img.height != h) throw new Bad(at, "the PNG is " + img.width + "×" + img.height + ", the file says "
                + w + "×" + h);
        return png;
    }

    /** Width and height from a PNG's IHDR chunk (bytes 16–23). */
    static int[] pngSize(byte[] png) {
        if (png.length < 24) throw new IllegalArgumentException("not a PNG: " + png.length + " bytes");
        int w = ((png[16] & 0xff) << 24) | ((png[17] & 0xff) << 16) | ((png[18] & 0xff) << 8) | (png[19] & 0xff);
        int h = ((png[20] & 0xff) << 24) | ((png[21] & 0xff) << 16) | ((png[22] & 0xff) << 8) | (png[23] & 0xff);
        return new int[] {w, h};
    }

    static String sha256(byte[] data) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(data));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("the JVM has no SHA-256", e);
        }
    }

    private static double[] numbers(ObjectNode o, String field) throws Bad {
        String at = AT + "." + field;
        JsonNode n = o.get(field);
        if (n == null) throw new Bad(at, "missing field");
        if (!n.isArray()) throw new Bad(at, "expected an array of numbers");
        double[] out = new double[n.size()];
        for (int i = 0; i < out.length; i++) {
            JsonNode v = n.get(i);
            if (!v.isNumber() || !Double.isFinite(v.doubleValue())) throw new Bad(at + "[" + i + "]", "expected a finite number");
            out[i] = v.doubleValue();
        }
        return out;
    }

    private static int[] indices(ObjectNode o, String field, int limit) throws Bad {
        String at = AT + "." + field;
        JsonNode n = o.get(field);
        if (n == null) throw new Bad(at, "missing field");
        if (!n.isArray() || n.size() == 0 || n.size() % 3 != 0) throw new Bad(at, "expected three indices per triangle");
        int[] out = new int[n.size()];
        for (int i = 0; i < out.length; i++) {
            JsonNode v = n.get(i);
            if (!v.isIntegralNumber() || !v.canConvertToInt() || v.intValue() < 0 || v.intValue() >= limit) {
                throw new Bad(at + "[" + i + "]", "expected an index 0–" + (limit - 1) + " into uv");
            }
            out[i] = v.intValue();
        }
        return out;
    }

    private static ObjectNode object(JsonNode n, String at) throws Bad {
        if (n == null || !n.isObject()) throw new Bad(at, "expected an object");
        return (ObjectNode) n;
    }

    private static String text(ObjectNode o, String at, String field) throws Bad {
        JsonNode n = o.get(field);
        if (n == null) throw new Bad(at + "." + field, "missing field");
        if (!n.isTextual()) throw new Bad(at + "." + field, "expected a string");
        return n.textValue();
    }

    private static int positive(ObjectNode o, String at, String field) throws Bad {
        JsonNode n = o.get(field);
        if (n == null || !n.isIntegralNumber() || !n.canConvertToInt() || n.intValue() < 1) {
            throw new Bad(at + "." + field, "missing or not a positive integer");
        }
        return n.intValue();
    }

    private static void allowOnly(ObjectNode o, String at, String... fields) throws Bad {
        Set<String> ok = Set.of(fields);
        for (Iterator<String> it = o.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!ok.contains(f)) throw new Bad(at + "." + f, "unknown field (known here: " + String.join(", ", fields) + ")");
        }
    }
}
