package org.facefit.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.ConstraintSet;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftFace;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftRectifier;
import org.facefit.craft.PullHandle;
import org.facefit.craft.PullStages;
import org.facefit.craft.script.ScriptPull;
import org.facefit.craft.CraftSession;
import org.facefit.craft.CraftStateIO;
import org.facefit.craft.FaceDistance;
import org.facefit.craft.PullMode;
import org.facefit.craft.script.CraftScript;
import org.facefit.craft.script.CraftScriptException;
import org.facefit.craft.script.CraftScriptReader;
import org.facefit.craft.script.ScriptRunner;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;
import org.facefit.files.AtomicFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.GlbWriter;
import org.facefit.mesh.io.ObjWriter;
import org.facefit.render.GlUnavailableException;

/**
 * {@code ./facefit craft --script pulls.json --out DIR}: crafts a face by pulling (second paper §3)
 * from the standard face with a script of pulls, and writes the face, renders and measurements.
 */
public final class CraftCommand implements Command {
    /** Millimetres per unit of the reference head (decimetres). */
    static final double MM_PER_UNIT = 100;

    @Override
    public String name() {
        return "craft";
    }

    @Override
    public String summary() {
        return "craft a face by pulling contour curves or points (a script of pulls)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit craft --script pulls.json [--mode M] [--target-sample SEED] [--no-render] --out DIR

                Starts from the standard face and applies the script's pulls in order: each grabs a
                point of a contour curve (or any vertex) and drags it; the segment of interest grows
                with the pull (peeling), the surface follows by Laplacian least squares with the
                anthropometric error term, and the result is rectified by the face space in the
                pull's mode. The script format is in docs/craft.md; examples are in examples/craft/.

                --script         the pulls (JSON, format facefit-craft-script)
                --mode           none, working-region, regional or global: overrides every pull's mode
                --target-sample  also report the mean vertex distance to the face space's sample SEED
                                 before and after (what examples/craft/*.json were written for)
                --teach DIR      also export the stages of the script's first pull (ROI, SOI, FAE targets,
                                 the result in every mode) as CSV and teach-craft-4-modes.png
                --no-render      skip the PNG files (no OpenGL needed)
                --out            the folder: face.obj, face.glb, before.png, after.png, measurements.json,
                                 craft.json (pulls, distances, the crafted face's state)

                Exit codes: 0 done, 1 unreadable or bad script, or unwritable output, 2 bad arguments.
                """;
    }

    /** The stages of the script's first pull, from the standard face. */
    private static PullStages firstPullStages(CraftScript script, CraftSession session, ReferenceModel ref, FaceSpace space,
            ConstraintSet norms) {
        ScriptPull p = script.pulls().get(0);
        CraftFace face = CraftFace.of(ref);
        PullHandle h = p.curve() != null ? PullHandle.curvePoint(p.curve(), p.point(), face.curve(p.curve())[p.point()])
                : PullHandle.anywhere(p.vertex());
        double[] d = p.moveMm();
        for (int i = 0; i < 3; i++) d[i] /= MM_PER_UNIT;
        return PullStages.of(face, session.standardFace(), h, d, script.steps(), session.options(), script.fae() ? norms : null,
                new CraftRectifier(space, ref));
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("script").option("mode").option("target-sample").option("out").option("teach").flag("no-render")
                .parse(args);
        if (!a.positional().isEmpty()) throw new CliException("unexpected argument "
                + a.positional().get(0) + " (see ./facefit craft --help)");
        Path scriptFile = Path.of(a.require("script"));
        Path dir = Path.of(a.require("out"));
        PullMode override = null;
        if (a.get("mode", null) != null) {
            try {
                override = PullMode.parse(a.get("mode", null));
            } catch (IllegalArgumentException e) {
                throw new CliException("--mode: " + e.getMessage());
            }
        }
        Long targetSeed = null;
        if (a.get("target-sample", null) != null) {
            try {
                targetSeed = Long.parseLong(a.get("target-sample", null));
            } catch (NumberFormatException e) {
                throw new CliException("--target-sample must be a whole number, got " + a.get("target-sample", null));
            }
        }
        String text;
        try {
            text = Files.readString(scriptFile, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new CliException(scriptFile + ": cannot read: " + e.getMessage(), 1);
        }
        ReferenceModel ref = ReferenceModel.embedded();
        FaceSpace space = FaceSpaces.defaultSpace();
        ConstraintSet norms = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        CraftSession probe = new CraftSession(ref, null, null, CraftOptions.defaults());
        CraftScript script;
        try {
            script = CraftScriptReader.read(text, scriptFile.toString(), probe.face());
        } catch (CraftScriptException e) {
            throw new CliException(e.getMessage(), 1);
        }
        CraftSession session = new CraftSession(ref, space, script.fae() ? norms : null, CraftOptions.defaults());
        double[] before = session.positions();
        List<ScriptRunner.PullResult> results;
        try {
            results = ScriptRunner.run(script, session, MM_PER_UNIT, override);
        } catch (CraftScriptException e) {
            throw new CliException(e.getMessage(), 1);
        }
        double[] after = session.positions();
        ObjectMapper om = new ObjectMapper();
        ObjectNode summary = om.createObjectNode();
        summary.put("script", scriptFile.toString());
        summary.put("modeOverride", override == null ? null : override.id());
        summary.put("steps", script.steps());
        summary.put("fae", script.fae());
        ArrayNode ps = summary.putArray("pulls");
        for (ScriptRunner.PullResult r : results) {
            ObjectNode o = ps.addObject();
            o.put("at", r.pull().where());
            o.put("mode", r.mode().id());
            o.put("vertex", r.vertex());
            o.put("askedMm", r.askedMm());
            o.put("movedMm", r.movedMm());
        }
        if (targetSeed != null) {
            double[] target = space.sample(targetSeed);
            ObjectNode t = summary.putObject("target");
            t.put("faceSpaceSample", targetSeed);
            t.put("meanDistanceBeforeMm", FaceDistance.mean(before, target) * MM_PER_UNIT);
            t.put("meanDistanceAfterMm", FaceDistance.mean(after, target) * MM_PER_UNIT);
            // a baseline: the standard face projected into the global space, without any pull
            t.put("standardProjectedMm", FaceDistance.mean(space.global().projectFace(before), target) * MM_PER_UNIT);
            t.put("faceMeanDistanceBeforeMm", FaceDistance.mean(before, target, FaceDistance.faceVertices(ref)) * MM_PER_UNIT);
            t.put("faceMeanDistanceAfterMm", FaceDistance.mean(after, target, FaceDistance.faceVertices(ref)) * MM_PER_UNIT);
            out.printf(java.util.Locale.ROOT, "mean vertex distance to sample %d: %.2f mm before, %.2f mm after"
                    + " (standard face projected: %.2f mm; face regions: %.2f → %.2f mm)%n", targetSeed,
                    t.get("meanDistanceBeforeMm").asDouble(), t.get("meanDistanceAfterMm").asDouble(),
                    t.get("standardProjectedMm").asDouble(),
                    t.get("faceMeanDistanceBeforeMm").asDouble(), t.get("faceMeanDistanceAfterMm").asDouble());
        }
        summary.set("state", CraftStateIO.toJson(session.state(), om));
        FaceMeasurer measurer = new FaceMeasurer(norms, MM_PER_UNIT);
        ObjectNode measurements = om.createObjectNode();
        measurements.set("before", measurer.measure(before, ref.landmarks()).toJson(om));
        measurements.set("after", measurer.measure(after, ref.landmarks()).toJson(om));
        try {
            Files.createDirectories(dir);
            Mesh face = session.mesh();
            ObjWriter.write(face, dir.resolve("face.obj"));
            GlbWriter.write(face, null, dir.resolve("face.glb"));
            AtomicFiles.write(dir.resolve("measurements.json"), (measurements.toPrettyString() + "\n").getBytes(StandardCharsets.UTF_8),
                    false);
            AtomicFiles.write(dir.resolve("craft.json"), (summary.toPrettyString() + "\n").getBytes(StandardCharsets.UTF_8), false);
            if (!a.has("no-render")) CraftImages.write(ref, before, after, dir);
            if (a.get("teach", null) != null && !script.pulls().isEmpty()) {
                CraftTeachExport.write(firstPullStages(script, session, ref, space, norms), ref, Path.of(a.get("teach", null)),
                        !a.has("no-render"));
            }
        } catch (GlUnavailableException e) {
            throw new CliException(e.getMessage(), 1);
        } catch (IOException e) {
            throw new CliException(dir + ": cannot write: " + e.getMessage(), 1);
        }
        out.println("applied " + results.size() + " pulls; wrote face.obj, face.glb, measurements.json, craft.json"
                + (a.has("no-render") ? "" : ", before.png, after.png") + " to " + dir);
        return 0;
    }
}
