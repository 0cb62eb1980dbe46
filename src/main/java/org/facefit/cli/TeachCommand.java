package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.teach.StageFile;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;

/**
 * {@code ./facefit teach --out DIR [--project FILE]}: exports every stage of the teaching stepper
 * (PNG + CSV), headless. The command parses the arguments and runs {@link TeachPipeline} (core); the
 * stage pictures are painted by the stepper's own painter in {@code ui.teach}, which this package
 * must not see, so the writing of the files is handed in as an {@link Exporter} by the launcher
 * ({@code org.facefit.launch.Launcher}) that composes the command line. The exported PNGs are thus
 * the very pictures the stepper shows.
 */
public final class TeachCommand implements Command {
    private final Exporter exporter;

    /** Writes the picture and numbers of every stage of {@code data} into {@code dir} (created if missing). */
    @FunctionalInterface
    public interface Exporter {
        List<StageFile> exportAll(TeachData data, Path dir) throws IOException;
    }

    public TeachCommand(Exporter exporter) {
        this.exporter = exporter;
    }

    @Override public String name() { return "teach"; }

    @Override public String summary() { return "export the teaching stepper's stages (PNG + CSV) headless"; }

    @Override public String usage() {
        return """
                Usage: ./facefit teach --out DIR [--project FILE] [--vertex N]

                Runs the mapping of a project step by step (feature points, contours, flattening,
                mean-value weights, barycentric transfer, UVs, textured model, template fit, drag and
                remap) and writes teach-N-stage.png and teach-N-stage.csv for each stage into DIR.

                Options:
                  --out DIR        the folder to write (created if missing; required)
                  --project FILE   a .facefit project (default: the embedded default project)
                  --vertex N       the vertex whose mean-value weights are shown (default: one near the
                                   centre of the flattened face; must be inside the face region)
                """;
    }

    @Override
    public int run(List<String> argv, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("out").option("project").option("vertex").parse(argv);
        if (!a.positional().isEmpty()) {
            throw new CliException("unexpected argument '" + a.positional().get(0) + "' (see ./facefit teach --help)");
        }
        Path dir = Path.of(a.require("out"));
        if (Files.exists(dir) && !Files.isDirectory(dir)) throw new CliException(dir + ": exists and is not a folder");
        Project project;
        try {
            project = a.has("project") ? ProjectIO.read(a.path("project")) : Project.defaultProject();
        } catch (IOException e) {
            throw new CliException(e.getMessage());
        }
        TeachData data;
        try {
            TeachPipeline.Inputs in = TeachPipeline.load(project);
            int vertex = a.intValue("vertex", -1, -1, in.mesh().vertexCount() - 1);
            data = TeachPipeline.compute(in.mesh(), in.texture(), project, -1);
            if (vertex >= 0) {
                if (!TeachPipeline.isInterior(data, vertex)) {
                    throw new CliException("--vertex " + vertex + ": not an interior vertex of the face region");
                }
                data = TeachPipeline.withVertex(data, vertex);
            }
        } catch (IOException e) {
            throw new CliException(e.getMessage());
        } catch (IllegalArgumentException e) {
            throw new CliException("cannot map " + a.get("project", "the default project") + ": " + e.getMessage());
        }
        try {
            for (StageFile w : exporter.exportAll(data, dir)) {
                out.println(w.png() + "  " + w.csv() + " (" + w.rows() + " rows)");
            }
        } catch (IOException e) {
            throw new CliException(dir + ": cannot write: " + e.getMessage());
        }
        return 0;
    }
}
