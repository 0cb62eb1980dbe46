package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.facefit.anthropometry.AnthropometryReport;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.FaceMeasurer;
import org.facefit.anthropometry.SourceSet;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.FaceSpaceIO;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.ScanAligner;
import org.facefit.facespace.ScanFolderImport;
import org.facefit.facespace.TargetLibrary;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.render.GlUnavailableException;
import org.facefit.teach.space.FaceSpaceLesson;

/**
 * {@code ./facefit facespace build|info|sample}: builds the two-level face space (global PCA and one
 * per region) from the built-in MakeHuman population, describes a face-space file, and samples a
 * face from it as a mesh in the reference topology.
 */
public final class FaceSpaceCommand implements Command {
    @Override
    public String name() {
        return "facespace";
    }

    @Override
    public String summary() {
        return "build, describe or sample the PCA face space (global and per region)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit facespace build (--makehuman [--count N] [--seed S] [--targets DIR] | --from DIR) [--keep F] --out FS
                       ./facefit facespace info [FS] [--out DIR]
                       ./facefit facespace sample [FS] [--seed S] --out face.obj
                       ./facefit facespace teach [FS] --out DIR

                build   samples N faces (default 200) from the bundled MakeHuman targets with seed S
                        (default 1), aligns each rigidly to the reference face, and builds a global PCA
                        space and one per face region, each keeping the modes that explain F of the
                        variance (default 0.98). --targets DIR reads the targets from a folder laid
                        out like shared/data/makehuman-targets instead.
                        --from DIR imports a folder of OBJ/PLY faces instead: a mesh with NAME.landmarks.json
                        beside it (Farkas codes -> [x, y, z]) is aligned by landmark similarity, RBF warp
                        and closest-point projection; one without must have the reference's vertices.
                        Each file is reported (residuals) or rejected with a reason; the rest go on.
                info    vertex and face counts, and per space its modes, variances and explained share
                        (cumulative), plus the anthropometry of the mean face (Weinberg 2016 norms).
                        --out DIR also writes variance.png (explained variance per mode, global and
                        per region), modes-global.png (mean and ±3 SD of the first 3 global modes,
                        front and side), modes-regions.png (each region's first mode on the mean
                        face) and mean-anthropometry.txt/.json. The renders need offscreen OpenGL.
                sample  a random face of the global space (coefficients ~ N(0, variance), clamped to
                        ±3 SD, seed S, default 1), written as OBJ or PLY in the reference topology.
                teach   the face-space lesson (curves, population, mean and modes, regions, landmarks,
                        a proportion): teach-space-N-stage.csv and .html per stage into DIR, on the
                        first 24 faces of the built-in population.
                Without FS, info, sample and teach use the default face space (the built-in population,
                200 faces, seed 1): built once (about 5 s) and cached in the user's cache folder.

                Exit codes: 0 done, 1 unreadable or bad file, 2 bad arguments.
                """;
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        if (args.isEmpty()) throw new CliException("needs a subcommand: build, info, sample or teach (see ./facefit facespace --help)");
        List<String> rest = args.subList(1, args.size());
        return switch (args.get(0)) {
            case "build" -> build(rest, out);
            case "info" -> info(rest, out, err);
            case "sample" -> sample(rest, out);
            case "teach" -> teach(rest, out);
            default -> throw new CliException("unknown subcommand '" + args.get(0) + "' (build, info, sample or teach)");
        };
    }

    private int build(List<String> args, PrintStream out) throws CliException {
        Args a = new Args(name() + " build").flag("makehuman").option("from").option("count").option("seed").option("keep")
                .option("targets").option("out").parse(args);
        if (a.has("makehuman") == a.has("from")) throw new CliException("build needs one population source: --makehuman or --from DIR");
        if (!a.positional().isEmpty()) throw new CliException("build takes no file arguments, got " + a.positional().get(0));
        Path outFile = Path.of(a.require("out"));
        int count = a.intValue("count", PopulationSampler.Config.DEFAULT_COUNT, 2, 100_000);
        long seed = a.intValue("seed", (int) PopulationSampler.Config.DEFAULT_SEED, Integer.MIN_VALUE, Integer.MAX_VALUE);
        double keep = a.doubleValue("keep", PcaBuilder.DEFAULT_KEEP);
        if (!(keep > 0 && keep <= 1)) throw new CliException("--keep must be in (0, 1], got " + keep);
        if (a.has("from")) return buildFrom(a.path("from"), outFile, keep, out);
        Path targets = a.path("targets");
        TargetLibrary lib;
        try {
            lib = targets == null ? TargetLibrary.embedded() : TargetLibrary.fromDirectory(targets);
        } catch (IOException e) {
            throw new CliException((targets == null ? "bundled targets" : targets.toString()) + ": " + e.getMessage(), 1);
        }
        ReferenceModel ref = ReferenceModel.embedded();
        long t0 = System.nanoTime();
        List<double[]> faces = new PopulationSampler(lib, ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults().withCount(count).withSeed(seed), ref);
        FaceSpace fs = write(FaceSpace.build(faces, ref, keep), outFile);
        out.printf(Locale.ROOT, "built %s from %d faces (seed %d) in %.1f s: ", outFile, count, seed, (System.nanoTime() - t0) / 1e9);
        out.println(modes(fs));
        return 0;
    }

    private int buildFrom(Path dir, Path outFile, double keep, PrintStream out) throws CliException {
        ReferenceModel ref = ReferenceModel.embedded();
        ScanFolderImport.Result r;
        try {
            r = ScanFolderImport.run(dir, ref, ScanAligner.DEFAULT_LAMBDA);
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
        r.accepted().forEach(out::println);
        for (String line : r.rejected()) out.println("rejected " + line);
        if (r.faces().size() < 2) throw new CliException(dir + ": " + r.faces().size() + " usable faces, a face space needs at least 2", 1);
        FaceSpace fs = write(FaceSpace.build(r.faces(), ref, keep), outFile);
        out.println("built " + outFile + " from " + r.faces().size() + " faces (" + r.rejected().size() + " rejected): " + modes(fs));
        return 0;
    }

    private static FaceSpace write(FaceSpace fs, Path outFile) throws CliException {
        try {
            FaceSpaceIO.write(fs, outFile);
        } catch (IOException e) {
            throw new CliException(outFile + ": cannot write: " + e.getMessage(), 1);
        }
        return fs;
    }

    private static String modes(FaceSpace fs) {
        StringBuilder sb = new StringBuilder("global " + fs.global().modeCount() + " modes");
        for (FaceRegion r : FaceRegion.values()) {
            sb.append(", ").append(r.name().toLowerCase(Locale.ROOT)).append(' ').append(fs.region(r).modeCount());
        }
        return sb.toString();
    }

    static FaceSpace load(Path file) throws CliException {
        try {
            return FaceSpaceIO.read(file);
        } catch (IOException e) {
            String m = e.getMessage();
            throw new CliException(m != null && m.startsWith(file.toString()) ? m : file + ": " + m, 1);
        }
    }

    /** The default face space; says so when it has to be built first. */
    static FaceSpace loadDefault(PrintStream out) throws CliException {
        if (!FaceSpaces.isCached()) out.println("building the default face space once (about 5 s), cached at " + FaceSpaces.defaultFile());
        try {
            return FaceSpaces.defaultSpace();
        } catch (UncheckedIOException e) {
            throw new CliException("default face space: " + e.getMessage(), 1);
        }
    }

    private int info(List<String> args, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name() + " info").option("out").parse(args);
        List<String> files = a.positional();
        if (files.size() > 1) throw new CliException("info takes at most one face-space file, got " + files.size());
        FaceSpace fs = files.isEmpty() ? loadDefault(out) : load(Path.of(files.get(0)));
        out.println("file:        " + (files.isEmpty() ? "default, " + FaceSpaces.defaultFile() : files.get(0)));
        out.println("vertices:    " + fs.vertexCount());
        out.println("faces:       " + fs.global().sampleCount());
        out.printf(Locale.ROOT, "keep:        %.4f of the variance per space%n", fs.keepFraction());
        describe("global", fs.global(), out);
        for (FaceRegion r : FaceRegion.values()) describe(r.name().toLowerCase(Locale.ROOT), fs.region(r), out);
        ReferenceModel ref = ReferenceModel.embedded();
        AnthropometryReport report = null;
        if (ref.mesh().vertexCount() == fs.vertexCount()) {
            FaceMeasurer m = new FaceMeasurer(AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F"), 100);
            report = m.measure(fs.meanFace(), ref.landmarks());
            out.println("anthropometry of the mean face:");
            out.print(report.toTable());
        }
        return a.has("out") ? writeImages(fs, ref, report, a.path("out"), out, err) : 0;
    }

    private static int writeImages(FaceSpace fs, ReferenceModel ref, AnthropometryReport report, Path dir, PrintStream out,
                                   PrintStream err) throws CliException {
        FaceSpaceImages images = new FaceSpaceImages(fs, ref, dir);
        int code = 0;
        try {
            Files.createDirectories(dir);
            images.writePlot();
            if (report != null) images.writeAnthropometry(report);
            if (report != null) {
                try {
                    images.writeRenders();
                } catch (GlUnavailableException e) {
                    err.println("no mode renders: " + e.getMessage());
                    code = 1;
                }
            } else {
                err.println("no mode renders: the space has " + fs.vertexCount() + " vertices, the reference head "
                        + ref.mesh().vertexCount());
            }
        } catch (IOException e) {
            throw new CliException(dir + ": cannot write: " + e.getMessage(), 1);
        }
        images.written().forEach(f -> out.println("wrote " + f));
        return code;
    }

    private static void describe(String name, PcaSpace s, PrintStream out) {
        out.printf(Locale.ROOT, "%s: %d vertices, %d modes, total variance %.6g%n", name, s.vertexCount(), s.modeCount(),
                s.totalVariance());
        for (int i = 0; i < s.modeCount(); i++) {
            out.printf(Locale.ROOT, "  mode %3d  variance %.6g  sd %.4g  explained %.4f%n", i + 1, s.variance(i),
                    Math.sqrt(s.variance(i)), s.explained(i + 1));
        }
    }

    private int teach(List<String> args, PrintStream out) throws CliException {
        Args a = new Args(name() + " teach").option("out").parse(args);
        if (a.positional().size() > 1) throw new CliException("teach takes at most one face-space file, got " + a.positional().size());
        Path dir = Path.of(a.require("out"));
        FaceSpace fs = a.positional().isEmpty() ? loadDefault(out) : load(Path.of(a.positional().get(0)));
        ReferenceModel ref = ReferenceModel.embedded();
        if (ref.mesh().vertexCount() != fs.vertexCount()) {
            throw new CliException(a.positional().get(0) + ": has " + fs.vertexCount() + " vertices, the reference head "
                    + ref.mesh().vertexCount(), 1);
        }
        TargetLibrary lib;
        try {
            lib = TargetLibrary.embedded();
        } catch (IOException e) {
            throw new CliException("bundled targets: " + e.getMessage(), 1);
        }
        List<double[]> faces = new PopulationSampler(lib, ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults().withCount(FaceSpaceLesson.FACES), ref);
        try {
            FaceSpaceTeachExport.write(FaceSpaceLesson.of(ref, fs, faces), dir).forEach(out::println);
        } catch (IOException e) {
            throw new CliException(dir + ": cannot write: " + e.getMessage(), 1);
        }
        return 0;
    }

    private int sample(List<String> args, PrintStream out) throws CliException {
        Args a = new Args(name() + " sample").option("seed").option("out").parse(args);
        if (a.positional().size() > 1) throw new CliException("sample takes at most one face-space file, got " + a.positional().size());
        Path outFile = Path.of(a.require("out"));
        long seed = a.intValue("seed", 1, Integer.MIN_VALUE, Integer.MAX_VALUE);
        String file = a.positional().isEmpty() ? "default face space" : a.positional().get(0);
        FaceSpace fs = a.positional().isEmpty() ? loadDefault(out) : load(Path.of(file));
        ReferenceModel ref = ReferenceModel.embedded();
        if (ref.mesh().vertexCount() != fs.vertexCount()) {
            throw new CliException(file + ": has " + fs.vertexCount() + " vertices, the reference head " + ref.mesh().vertexCount(), 1);
        }
        Mesh mesh = ref.mesh().copy();
        double[] p = fs.sample(seed);
        System.arraycopy(p, 0, mesh.positions(), 0, p.length);
        mesh.markPositionsChanged();
        try {
            if (outFile.getParent() != null) Files.createDirectories(outFile.getParent());
            MeshIO.write(mesh, outFile);
        } catch (IOException e) {
            throw new CliException(outFile + ": cannot write: " + e.getMessage(), 1);
        }
        out.println("wrote " + outFile + " (seed " + seed + ")");
        return 0;
    }
}
