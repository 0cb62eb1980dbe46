package org.facefit.project;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.correspond.TexturePoint;
import org.facefit.craft.CraftState;
import org.facefit.craft.CraftStateIO;

/**
 * Reads a project's JSON tree into a {@link Project} for {@link ProjectIO}, naming the JSON path of anything wrong
 * (a {@link ProjectFormatException}: file, path, problem; every field in docs/project-format.md).
 */
final class ProjectReader {
    private final String file;

    ProjectReader(String file) {
        this.file = file;
    }

    ProjectFormatException bad(String path, String problem) {
        return new ProjectFormatException(file, path, 0, 0, problem);
    }

    Project project(JsonNode root) throws ProjectFormatException {
        ObjectNode o = object(root, "$");
        String format = string(o, "$", "format");
        if (!ProjectIO.FORMAT.equals(format)) throw bad("$.format", "expected \"" + ProjectIO.FORMAT + "\", found \"" + format
                + "\" (not a FaceFit project file)");
        int version = integer(o, "$", "version");
        if (version > ProjectIO.VERSION) {
            throw bad("$.version", "format version " + version + " is newer than this FaceFit reads (up to " + ProjectIO.VERSION
                    + "); open it with a newer FaceFit");
        }
        if (version < 1) throw bad("$.version", "format version " + version + " does not exist (versions start at 1)");
        allowOnly(o, "$", "format", "version", "mesh", "texture", "correspondences", "contours", "templates", "mapping", "craft",
                "paint");
        String mesh = nonBlank(o, "$", "mesh"), texture = nonBlank(o, "$", "texture");
        if (Project.isEmbedded(mesh) && !mesh.equals(Project.EMBEDDED_HEAD)) {
            throw bad("$.mesh", "unknown embedded mesh \"" + mesh + "\" (the one embedded mesh is \"" + Project.EMBEDDED_HEAD + "\")");
        }
        if (Project.isEmbedded(texture) && !texture.equals(Project.EMBEDDED_PORTRAIT)) {
            throw bad("$.texture", "unknown embedded texture \"" + texture + "\" (the one embedded texture is \""
                    + Project.EMBEDDED_PORTRAIT + "\")");
        }
        Project p = new Project(mesh, texture);
        ArrayNode cs = array(require(o, "$", "correspondences"), "$.correspondences");
        for (int i = 0; i < cs.size(); i++) {
            String at = "$.correspondences[" + i + "]";
            Correspondence c = correspondence(cs.get(i), at);
            if (p.correspondences().contains(c.id())) throw bad(at + ".id", "id " + c.id() + " is used twice");
            p.correspondences().add(c);
        }
        if (o.has("contours")) {
            ArrayNode contours = array(o.get("contours"), "$.contours");
            Set<FeatureContour.Name> seen = new HashSet<>();
            for (int i = 0; i < contours.size(); i++) {
                String at = "$.contours[" + i + "]";
                FeatureContour c = contour(contours.get(i), at, p);
                if (!seen.add(c.name())) throw bad(at + ".name", "contour " + c.name() + " appears twice");
                p.setContour(c);
            }
            upgradeMouthOutline(p, version);
        }
        if (o.has("templates")) {
            ObjectNode t = object(o.get("templates"), "$.templates");
            for (Map.Entry<String, JsonNode> e : t.properties()) {
                String at = "$.templates." + e.getKey();
                if (e.getKey().isBlank()) throw bad(at, "template name is empty");
                p.setTemplate(e.getKey(), template(e.getValue(), at));
            }
        }
        if (o.has("mapping")) p.setMapping(mapping(o.get("mapping"), "$.mapping"));
        if (o.has("craft")) p.setCraft(craft(o.get("craft")));
        if (o.has("paint")) {
            if (version < 5) throw bad("$.paint", "a paint section needs format version 5, the file says " + version);
            try {
                p.setPainting(PaintingIO.fromJson(o.get("paint")));
            } catch (PaintingIO.Bad e) {
                throw bad(e.path, e.getMessage());
            }
        }
        return p;
    }

    /** The crafted face (version 4); its vertex count is the one it declares, checked against the face when restored. */
    CraftState craft(JsonNode n) throws ProjectFormatException {
        object(n, "$.craft");
        JsonNode count = n.path("vertexCount");
        if (!count.canConvertToInt() || count.intValue() < 1) throw bad("$.craft.vertexCount", "missing or not a positive integer");
        try {
            return CraftStateIO.fromJson(n, "craft", count.intValue());
        } catch (IOException e) {
            throw bad("$.craft", e.getMessage().replaceFirst("^craft: ", ""));
        }
    }

    /**
     * Versions 1 and 2 gave a MOUTH_OUTER contour no meaning of its own: it bounded the mouth
     * opening as MOUTH_INNER does. From version 3 it is the lips' outline; an older file's
     * MOUTH_OUTER without a MOUTH_INNER is read as the MOUTH_INNER it stood for.
     */
    void upgradeMouthOutline(Project p, int version) {
        if (version >= 3 || p.contour(FeatureContour.Name.MOUTH_INNER).isPresent()) return;
        p.contour(FeatureContour.Name.MOUTH_OUTER).ifPresent(outer -> {
            p.removeContour(FeatureContour.Name.MOUTH_OUTER);
            p.setContour(new FeatureContour(FeatureContour.Name.MOUTH_INNER, outer.closed(), outer.ids()));
        });
    }

    Correspondence correspondence(JsonNode n, String at) throws ProjectFormatException {
        ObjectNode o = object(n, at);
        allowOnly(o, at, "id", "name", "mesh", "texture");
        int id = integer(o, at, "id");
        if (id < 0) throw bad(at + ".id", "id must be 0 or more, found " + id);
        String name = o.has("name") ? string(o, at, "name") : null;
        String mat = at + ".mesh";
        ObjectNode m = object(require(o, at, "mesh"), mat);
        SurfacePoint sp;
        if (m.has("vertex")) {
            allowOnly(m, mat, "vertex");
            int v = integer(m, mat, "vertex");
            if (v < 0) throw bad(mat + ".vertex", "vertex id must be 0 or more, found " + v);
            sp = SurfacePoint.ofVertex(v);
        } else if (m.has("triangle")) {
            allowOnly(m, mat, "triangle", "barycentric");
            int t = integer(m, mat, "triangle");
            if (t < 0) throw bad(mat + ".triangle", "triangle id must be 0 or more, found " + t);
            double[] b = numbers(require(m, mat, "barycentric"), mat + ".barycentric", 3);
            try {
                sp = SurfacePoint.onTriangle(t, b[0], b[1], b[2]);
            } catch (IllegalArgumentException e) {
                throw bad(mat + ".barycentric", e.getMessage());
            }
        } else {
            throw bad(mat, "needs \"vertex\" or \"triangle\" with \"barycentric\"");
        }
        double[] xy = numbers(require(o, at, "texture"), at + ".texture", 2);
        return new Correspondence(id, sp, new TexturePoint(xy[0], xy[1]), name);
    }

    FeatureContour contour(JsonNode n, String at, Project p) throws ProjectFormatException {
        ObjectNode o = object(n, at);
        allowOnly(o, at, "name", "closed", "ids");
        FeatureContour.Name name = enumValue(FeatureContour.Name.class, string(o, at, "name"), at + ".name");
        boolean closed = bool(o, at, "closed");
        ArrayNode ids = array(require(o, at, "ids"), at + ".ids");
        List<Integer> list = new ArrayList<>();
        Set<Integer> seen = new HashSet<>();
        for (int i = 0; i < ids.size(); i++) {
            String ia = at + ".ids[" + i + "]";
            JsonNode v = ids.get(i);
            if (!v.isIntegralNumber() || !v.canConvertToInt()) throw bad(ia,
                    "expected a correspondence id (integer), found " + describe(v));
            int id = v.intValue();
            if (!p.correspondences().contains(id)) throw bad(ia, "no correspondence has id " + id);
            if (!seen.add(id)) throw bad(ia, "id " + id + " repeats in the contour");
            list.add(id);
        }
        if (closed && list.size() < 3) throw bad(at + ".ids", "a closed contour needs at least 3 ids, found " + list.size());
        return new FeatureContour(name, closed, list);
    }

    TemplateSettings template(JsonNode n, String at) throws ProjectFormatException {
        ObjectNode o = object(n, at);
        allowOnly(o, at, "open", "parameters");
        boolean open = o.has("open") ? bool(o, at, "open") : true;
        Map<String, Double> params = new LinkedHashMap<>();
        if (o.has("parameters")) {
            ObjectNode ps = object(o.get("parameters"), at + ".parameters");
            for (Map.Entry<String, JsonNode> e : ps.properties()) {
                params.put(e.getKey(), finite(e.getValue(), at + ".parameters." + e.getKey()));
            }
        }
        return new TemplateSettings(open, params);
    }

    MappingOptions mapping(JsonNode n, String at) throws ProjectFormatException {
        ObjectNode o = object(n, at);
        allowOnly(o, at, "parameterization", "region", "interpolateContours", "fillOutside");
        MappingOptions d = MappingOptions.defaults();
        String param = o.has("parameterization") ? string(o, at, "parameterization") : d.parameterization();
        if (!MappingOptions.PARAMETERIZATIONS.contains(param)) {
            throw bad(at + ".parameterization", "unknown parameterization \"" + param + "\" (known: "
                    + String.join(", ", MappingOptions.PARAMETERIZATIONS) + ")");
        }
        FeatureContour.Name region = o.has("region")
                ? enumValue(FeatureContour.Name.class, string(o, at, "region"), at + ".region") : d.region();
        boolean interp = o.has("interpolateContours") ? bool(o, at, "interpolateContours") : d.interpolateContours();
        // version 1 files have no fillOutside: they get the default (auto)
        String fill = o.has("fillOutside") ? string(o, at, "fillOutside") : d.fillOutside();
        if (!MappingOptions.FILL_OUTSIDE_VALUES.contains(fill)) {
            throw bad(at + ".fillOutside", "unknown value \"" + fill + "\" (known: "
                    + String.join(", ", MappingOptions.FILL_OUTSIDE_VALUES) + ")");
        }
        return new MappingOptions(param, region, interp, fill);
    }

    // --- field helpers ---

    JsonNode require(ObjectNode o, String at, String field) throws ProjectFormatException {
        JsonNode n = o.get(field);
        if (n == null) throw bad(at + "." + field, "missing field");
        return n;
    }

    ObjectNode object(JsonNode n, String at) throws ProjectFormatException {
        if (!n.isObject()) throw bad(at, "expected an object, found " + describe(n));
        return (ObjectNode) n;
    }

    ArrayNode array(JsonNode n, String at) throws ProjectFormatException {
        if (!n.isArray()) throw bad(at, "expected an array, found " + describe(n));
        return (ArrayNode) n;
    }

    String string(ObjectNode o, String at, String field) throws ProjectFormatException {
        JsonNode n = require(o, at, field);
        if (!n.isTextual()) throw bad(at + "." + field, "expected a string, found " + describe(n));
        return n.textValue();
    }

    String nonBlank(ObjectNode o, String at, String field) throws ProjectFormatException {
        String s = string(o, at, field);
        if (s.isBlank()) throw bad(at + "." + field, "must not be empty");
        return s;
    }

    int integer(ObjectNode o, String at, String field) throws ProjectFormatException {
        JsonNode n = require(o, at, field);
        if (!n.isIntegralNumber() || !n.canConvertToInt()) throw bad(at + "." + field, "expected an integer, found " + describe(n));
        return n.intValue();
    }

    boolean bool(ObjectNode o, String at, String field) throws ProjectFormatException {
        JsonNode n = require(o, at, field);
        if (!n.isBoolean()) throw bad(at + "." + field, "expected true or false, found " + describe(n));
        return n.booleanValue();
    }

    double finite(JsonNode n, String at) throws ProjectFormatException {
        if (!n.isNumber() || !Double.isFinite(n.doubleValue())) throw bad(at, "expected a finite number, found " + describe(n));
        return n.doubleValue();
    }

    double[] numbers(JsonNode n, String at, int count) throws ProjectFormatException {
        ArrayNode a = array(n, at);
        if (a.size() != count) throw bad(at, "expected " + count + " numbers, found " + a.size());
        double[] out = new double[count];
        for (int i = 0; i < count; i++) out[i] = finite(a.get(i), at + "[" + i + "]");
        return out;
    }

    <E extends Enum<E>> E enumValue(Class<E> type, String s, String at) throws ProjectFormatException {
        for (E e : type.getEnumConstants()) if (e.name().equals(s)) return e;
        List<String> known = new ArrayList<>();
        for (E e : type.getEnumConstants()) known.add(e.name());
        throw bad(at, "unknown value \"" + s + "\" (known: " + String.join(", ", known) + ")");
    }

    void allowOnly(ObjectNode o, String at, String... fields) throws ProjectFormatException {
        Set<String> ok = Set.of(fields);
        for (Iterator<String> it = o.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!ok.contains(f)) throw bad(at + "." + f, "unknown field (known here: " + String.join(", ", fields) + ")");
        }
    }

    static String describe(JsonNode n) {
        if (n.isNull()) return "null";
        if (n.isTextual()) return "the string \"" + n.textValue() + "\"";
        if (n.isBoolean()) return n.booleanValue() ? "true" : "false";
        if (n.isNumber()) return "the number " + n.asText();
        if (n.isArray()) return "an array";
        if (n.isObject()) return "an object";
        return n.getNodeType().toString().toLowerCase();
    }
}
