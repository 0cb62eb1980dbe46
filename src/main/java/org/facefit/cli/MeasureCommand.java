package org.facefit.cli;

import org.facefit.files.InputFiles;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.ReferenceModel;
import org.facefit.files.AtomicFiles;
import org.facefit.mesh.Mesh;

/**
 * {@code ./facefit measure MESH}: the facial anthropometry of a face (every measurement and
 * proportion of one norm source and sex, with its z-score), as a table and as JSON.
 */
public final class MeasureCommand implements Command {
    @Override
    public String name() {
        return "measure";
    }

    @Override
    public String summary() {
        return "anthropometry of a face: measurements and proportions with z-scores";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit measure MESH [--landmarks L.json] [--source ID] [--sex F|M|U] [--mm-per-unit K] [--json OUT.json]

                Measures a face against facial anthropometry norms: every measurement (landmark
                distances with their axis component, depths, angles) and every proportion (ratio of
                two measurements) with its norm, SD and z-score. Prints a table; --json writes the
                report as JSON (--json - prints the JSON instead of the table).

                MESH           OBJ or PLY. Without --landmarks it must be in the reference topology
                               (the embedded head's vertices), and the reference face's landmarks are used.
                --landmarks    JSON object {"code": vertexId, ...} (or {"landmarks": {...}}) for other meshes
                --source       weinberg2016 (default; 3D photogrammetry, with SDs), farkas-naw (women,
                               means only) or farkas1994 (sex U, means only)
                --sex          F (default), M, or U for farkas1994
                --mm-per-unit  millimetres per mesh unit (default 100: the head is in decimetres)

                Exit codes: 0 done, 1 unreadable or unusable file, 2 bad arguments.
                """;
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("landmarks").option("source").option("sex").option("mm-per-unit").option("json").parse(args);
        if (a.positional().size() != 1) throw new CliException("needs exactly one mesh file, got " + a.positional().size()
                + " (see ./facefit measure --help)");
        Path file = Path.of(a.positional().get(0));
        SourceSet source;
        try {
            source = AnthropometryTable.source(a.get("source", SourceSet.WEINBERG_2016.id()));
        } catch (IllegalArgumentException e) {
            throw new CliException(e.getMessage());
        }
        String sex = a.get("sex", source == SourceSet.FARKAS_1994 ? "U" : "F");
        double mm = a.doubleValue("mm-per-unit", 100);
        if (!(mm > 0)) throw new CliException("--mm-per-unit must be positive, got " + mm);
        ConstraintSet set;
        try {
            set = AnthropometryTable.embedded().constraintSet(source, sex);
        } catch (IllegalArgumentException e) {
            throw new CliException(e.getMessage());
        }
        Mesh mesh = InfoCommand.read(file).mesh();
        Map<String, Integer> landmarks = landmarks(a.path("landmarks"), mesh, file);
        for (Map.Entry<String, Integer> e : landmarks.entrySet()) {
            int v = e.getValue();
            if (v < 0 || v >= mesh.vertexCount()) {
                throw new CliException(file + ": landmark " + e.getKey() + " is vertex " + v + ", but the mesh has "
                        + mesh.vertexCount() + " vertices", 1);
            }
            if (!Double.isFinite(mesh.x(v)) || !Double.isFinite(mesh.y(v)) || !Double.isFinite(mesh.z(v))) {
                throw new CliException(file + ": landmark " + e.getKey() + " (vertex " + v + ") has a NaN or infinite coordinate", 1);
            }
        }
        AnthropometryReport report = new FaceMeasurer(set, mm).measure(mesh.positions(), landmarks);
        ObjectMapper om = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        String json = report.toJson(om).toPrettyString();
        String jsonOut = a.get("json", null);
        if ("-".equals(jsonOut)) {
            out.println(json);
            return 0;
        }
        out.println("mesh: " + file);
        out.print(report.toTable());
        if (jsonOut != null) {
            try {
                AtomicFiles.write(Path.of(jsonOut), (json + "\n").getBytes(StandardCharsets.UTF_8), false);
            } catch (IOException e) {
                throw new CliException(jsonOut + ": cannot write: " + e.getMessage(), 1);
            }
            out.println("wrote " + jsonOut);
        }
        return 0;
    }

    private static Map<String, Integer> landmarks(Path file, Mesh mesh, Path meshFile) throws CliException {
        if (file == null) {
            ReferenceModel ref = ReferenceModel.embedded();
            if (mesh.vertexCount() != ref.mesh().vertexCount()) {
                throw new CliException(meshFile + ": has " + mesh.vertexCount() + " vertices, the reference topology "
                        + ref.mesh().vertexCount()
                        + " (give --landmarks for other meshes)", 1);
            }
            return ref.landmarks();
        }
        JsonNode root;
        try {
            root = new ObjectMapper().readTree(InputFiles.readAllBytes(file));
        } catch (IOException e) {
            throw new CliException(file + ": cannot read landmarks: " + e.getMessage().lines().findFirst().orElse(""), 1);
        }
        JsonNode lm = root != null && root.has("landmarks") ? root.get("landmarks") : root;
        if (lm == null || !lm.isObject() || lm.isEmpty()) throw new CliException(file
                + ": expected a JSON object of landmark code -> vertex id", 1);
        Map<String, Integer> out = new LinkedHashMap<>();
        for (Map.Entry<String, JsonNode> e : lm.properties()) {
            if (!e.getValue().canConvertToInt()) throw new CliException(file + ": landmark " + e.getKey() + " is not a vertex id: "
                    + e.getValue(), 1);
            out.put(e.getKey(), e.getValue().intValue());
        }
        return out;
    }
}
