package org.facefit.project;

import org.facefit.files.InputFiles;
import org.facefit.files.AtomicFiles;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.file.AccessDeniedException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.Map;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.FeatureContour;
import org.facefit.correspond.SurfacePoint;
import org.facefit.craft.CraftStateIO;

/**
 * Reads and writes {@link Project} files: JSON, format {@value #FORMAT} version
 * {@value #VERSION} (every field is described in docs/project-format.md).
 *
 * <p>Writing is atomic: the JSON goes to a temporary file in the same folder, which is then renamed
 * over the target, so a crash never leaves a half-written project. Reading reports every problem as
 * a {@link ProjectFormatException} with a one-line message: file, line:column for a syntax error,
 * the JSON path for a missing or invalid field, or the version for a file from a newer FaceFit.
 */
public final class ProjectIO {
    /** The value of the {@code "format"} field. */
    public static final String FORMAT = "facefit-project";
    /** The format version this FaceFit writes and the newest it reads. */
    public static final int VERSION = 5;

    private static final ObjectMapper MAPPER = new ObjectMapper()
            .enable(DeserializationFeature.FAIL_ON_READING_DUP_TREE_KEY)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .enable(SerializationFeature.INDENT_OUTPUT);

    private ProjectIO() {
    }

    /** Reads a project file; relative sources in it resolve against its folder. */
    public static Project read(Path file) throws IOException {
        String name = file.toString();
        try (InputStream in = InputFiles.newInputStream(file)) {
            Path dir = file.toAbsolutePath().getParent();
            return read(in, name, dir);
        } catch (NoSuchFileException e) {
            throw new ProjectFormatException(name, null, 0, 0, "no such file");
        } catch (AccessDeniedException e) {
            throw new ProjectFormatException(name, null, 0, 0, "permission denied");
        } catch (InputFiles.NotRegularFileException e) {
            throw new ProjectFormatException(name, null, 0, 0, Files.isDirectory(file) ? "is a folder, not a project file" : e.getReason());
        } catch (ProjectFormatException e) {
            throw e;
        } catch (IOException e) {
            String why = Files.isDirectory(file) ? "is a folder, not a project file" : "cannot be read (" + e.getClass().getSimpleName()
                    + ": " + e.getMessage() + ")";
            throw new ProjectFormatException(name, null, 0, 0, why);
        }
    }

    /**
     * Reads a project from a stream; {@code displayName} names it in messages, {@code baseDirectory}
     * (may be null) is where relative sources resolve.
     */
    public static Project read(InputStream in, String displayName, Path baseDirectory) throws IOException {
        JsonNode root;
        try {
            root = MAPPER.readTree(in);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            String msg = firstLine(e.getOriginalMessage());
            if (loc != null) throw new ProjectFormatException(displayName, null, loc.getLineNr(), loc.getColumnNr(),
                    "JSON syntax error: " + msg);
            throw new ProjectFormatException(displayName, null, 0, 0, "JSON syntax error: " + msg);
        }
        if (root == null || root.isMissingNode()) throw new ProjectFormatException(displayName, null, 0, 0, "the file is empty");
        Project p = new ProjectReader(displayName).project(root);
        p.setBaseDirectory(baseDirectory);
        return p;
    }

    /** Jackson's message, one line, without its source-location boilerplate. */
    private static String firstLine(String s) {
        if (s == null) return "unreadable JSON";
        int nl = s.indexOf('\n');
        String line = nl < 0 ? s : s.substring(0, nl);
        if (line.startsWith("Trailing token")) return "unexpected content after the end of the top-level object";
        return line.replaceAll("\\s*\\(start marker at \\[Source: [^;]*; line: (\\d+), column: (\\d+)\\]\\)",
                " (opened at line $1, column $2)");
    }

    /** Writes the project atomically (temporary file in the same folder, then rename). */
    public static void write(Project project, Path file) throws IOException {
        AtomicFiles.write(file, out -> write(project, out));
    }

    /**
     * Writes the project's JSON to a stream (left open): the bytes of {@code MAPPER.writeValueAsBytes(toJson(project))}
     * and a newline. The painting's section, which is most of a painted project, is serialised once per painting
     * ({@link PaintingIO#indentedText}) and joined to the rest, so the autosave of a painted project stays as quick as
     * that of any other (1.3 ms instead of 75 ms for a 512² painting, best of 30 at load ~25).
     */
    public static void write(Project project, OutputStream out) throws IOException {
        ObjectNode root = toJson(project, false);
        byte[] bytes = MAPPER.writeValueAsBytes(root);
        if (project.painting().isPresent()) {
            String text = new String(bytes, java.nio.charset.StandardCharsets.UTF_8);
            if (!text.endsWith("\n}")) throw new IllegalStateException("unexpected end of the project JSON");
            String painting = PaintingIO.indentedText(project.painting().get(), MAPPER);
            bytes = (text.substring(0, text.length() - 2) + ",\n  \"paint\" : " + painting + "\n}")
                    .getBytes(java.nio.charset.StandardCharsets.UTF_8);
        }
        out.write(bytes);
        out.write('\n');
        out.flush();
    }

    /** The project as a JSON tree. */
    public static ObjectNode toJson(Project p) {
        return toJson(p, true);
    }

    private static ObjectNode toJson(Project p, boolean withPainting) {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode root = f.objectNode();
        root.put("format", FORMAT);
        root.put("version", VERSION);
        root.put("mesh", p.meshSource());
        root.put("texture", p.textureSource());
        ArrayNode cs = root.putArray("correspondences");
        for (Correspondence c : p.correspondences().all()) {
            ObjectNode o = cs.addObject();
            o.put("id", c.id());
            if (c.name() != null) o.put("name", c.name());
            ObjectNode m = o.putObject("mesh");
            SurfacePoint s = c.mesh();
            if (s.isVertex()) {
                m.put("vertex", s.vertex());
            } else {
                m.put("triangle", s.triangle());
                m.putArray("barycentric").add(s.b0()).add(s.b1()).add(s.b2());
            }
            o.putArray("texture").add(c.texture().x()).add(c.texture().y());
        }
        ArrayNode contours = root.putArray("contours");
        for (FeatureContour c : p.contours()) {
            ObjectNode o = contours.addObject();
            o.put("name", c.name().name());
            o.put("closed", c.closed());
            ArrayNode ids = o.putArray("ids");
            for (int id : c.ids()) ids.add(id);
        }
        ObjectNode templates = root.putObject("templates");
        for (Map.Entry<String, TemplateSettings> e : p.templates().entrySet()) {
            ObjectNode o = templates.putObject(e.getKey());
            o.put("open", e.getValue().open());
            ObjectNode params = o.putObject("parameters");
            for (Map.Entry<String, Double> q : e.getValue().parameters().entrySet()) params.put(q.getKey(), q.getValue());
        }
        ObjectNode mapping = root.putObject("mapping");
        mapping.put("parameterization", p.mapping().parameterization());
        mapping.put("region", p.mapping().region().name());
        mapping.put("interpolateContours", p.mapping().interpolateContours());
        mapping.put("fillOutside", p.mapping().fillOutside());
        p.craft().ifPresent(c -> root.set("craft", CraftStateIO.toJson(c, MAPPER)));
        if (withPainting) p.painting().ifPresent(q -> root.set("paint", PaintingIO.toJson(q)));
        return root;
    }
}
