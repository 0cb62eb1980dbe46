package org.facefit.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.facefit.files.AtomicFiles;
import org.facefit.linalg.MultigridSolver;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.FiniteValues;
import org.facefit.mesh.io.ObjWriter;
import org.facefit.param.BoundaryMapping;
import org.facefit.param.MeshRegion;
import org.facefit.param.Parameterizer;
import org.facefit.param.SolverKind;
import org.facefit.param.WeightKind;
import org.facefit.param.untangle.Untangler;
import org.facefit.quality.MappingQuality;
import org.facefit.quality.MappingQualityMeter;

/**
 * {@code ./facefit flatten MESH}: the parameterisation on its own (Floater's convex combination map,
 * the FaceFit paper §4.3): one boundary loop on the unit circle by arc length, the other loops free
 * (closed by a virtual vertex), the rest by the chosen weights; optionally untangled. Writes the UVs
 * as an OBJ and the timings of each stage, flips and stretch as JSON.
 */
public final class FlattenCommand implements Command {
    /** {@code --solver auto} takes the multigrid solver from this many vertices on: faster than the LU at 13k, 51k and 205k. */
    static final int MULTIGRID_FROM = 10_000;

    @Override
    public String name() {
        return "flatten";
    }

    @Override
    public String summary() {
        return "parameterise a mesh with a disk boundary: UVs and per-stage timings";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit flatten MESH [--boundary longest|N] [--weights mean-value|shape-preserving|uniform]
                                         [--solver auto|direct|multigrid] [--tolerance T] [--ordering KIND] [--untangle]
                                         [--repeat N] --out UV.obj [--metrics M.json]

                Flattens the whole mesh onto the unit disk: the pinned boundary loop goes on the circle
                of radius 1/2 centred at (1/2, 1/2) by arc length, every other boundary loop (eyes,
                mouth) is free, interior vertices are convex combinations of their neighbours.

                MESH          OBJ, PLY, STL or GLB with at least one boundary loop, one connected part
                --boundary    longest (default: the loop of greatest 3D length) or N, the N-th loop when
                              they are sorted by vertex count, most first (0 = the loop with most vertices)
                --weights     mean-value (default, Floater 2003), shape-preserving (Floater 1997), uniform (Tutte)
                --solver      direct: fill-reducing ordering, sparse LU, back-substitution; multigrid:
                              BiCGSTAB preconditioned by smoothed-aggregation multigrid, u and v each to the
                              relative residual T (its set-up is reported as factorMs, no ordering); auto
                              (default): multigrid from %d vertices on, direct below (the faster of the two
                              there, docs/benchmarks/flatten.md)
                --tolerance   the multigrid solver's relative residual ‖b − Ax‖/‖b‖ (default 5e-11)
                --ordering    fill-reducing ordering of the LU: nested-dissection (default), minimum-degree,
                              rcm or natural
                --untangle    make the map fold-free afterwards (Garanzha et al. 2021), boundary kept
                --repeat      flatten N times in this process (default 1) and report the run with the
                              least total time: later runs have a warmed-up JIT, like an interactive session
                --out         the mesh with per-vertex UVs, OBJ
                --metrics     JSON: vertices, unknowns, weightsMs, orderingMs, factorMs, solveMs,
                              untangleMs, totalMs (of the reported run; wall time), cpuMs (the least
                              process CPU time of one run, all threads),
                              firstTotalMs (the first run), runs, flips, degenerate, stretchL2, stretchLInf,
                              factorNonZeros, solver, iterations, relativeResidual

                Exit codes: 0 done, 1 unreadable, unusable or unwritable file, 2 bad arguments.
                """.formatted(MULTIGRID_FROM);
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("boundary").option("weights").option("out").option("metrics").option("repeat").option("ordering")
                .option("solver").option("tolerance")
                .flag("untangle").parse(args);
        if (a.positional().size() != 1) throw new CliException("needs exactly one mesh file, got " + a.positional().size()
                + " (see ./facefit flatten --help)");
        Path file = Path.of(a.positional().get(0));
        Path outFile = Path.of(a.require("out"));
        Path metricsFile = a.path("metrics");
        WeightKind kind = weights(a.get("weights", "mean-value"));
        String boundary = a.get("boundary", "longest");
        int loopIndex = loopIndex(boundary);
        int repeat = a.intValue("repeat", 1, 1, 1000);
        Parameterizer.OrderingKind ordering = ordering(a.get("ordering", "nested-dissection"));
        String solverName = a.get("solver", "auto");
        SolverKind explicitSolver = solverName.equals("auto") ? null : solver(solverName);
        double tolerance = tolerance(a.get("tolerance", String.valueOf(MultigridSolver.DEFAULT_TOLERANCE)));
        Mesh mesh = InfoCommand.read(file).mesh();
        if (mesh.triangleCount() == 0) throw new CliException(file + ": has no triangles", 1);
        double[] p = mesh.positions();
        for (int v = 0; v < mesh.vertexCount(); v++) {
            if (!Double.isFinite(p[3 * v]) || !Double.isFinite(p[3 * v + 1]) || !Double.isFinite(p[3 * v + 2])) {
                throw new CliException(file + ": vertex " + v + " has a NaN or infinite coordinate", 1);
            }
        }
        SolverKind solver = explicitSolver != null ? explicitSolver
                : mesh.vertexCount() >= MULTIGRID_FROM ? SolverKind.MULTIGRID : SolverKind.DIRECT;
        MeshRegion region = MeshRegion.all(mesh);
        List<int[]> loops = region.boundaryLoops();
        if (loops.isEmpty()) throw new CliException(file + ": is a closed surface (no boundary loop), it cannot be flattened", 1);
        if (loopIndex >= loops.size()) throw new CliException("--boundary " + loopIndex + ": the mesh has " + loops.size()
                + " boundary loops (0.." + (loops.size() - 1) + ")");
        int[] pinned = loopIndex < 0 ? region.outerLoop(p) : loops.get(loopIndex);
        if (pinned.length < 3) throw new CliException(file + ": the pinned boundary loop has only " + pinned.length + " vertices", 1);
        double[] circle = BoundaryMapping.toCircle(p, pinned, 0.5, 0.5, 0.5);
        Run best = null;
        double firstMs = 0, cpuMs = Double.POSITIVE_INFINITY;
        for (int r = 0; r < repeat; r++) {
            long c0 = processCpuNanos();
            Run run = flattenOnce(file, p, mesh, region, pinned, circle, kind, ordering, solver, tolerance, a.has("untangle"));
            cpuMs = Math.min(cpuMs, (processCpuNanos() - c0) / 1e6);
            if (r == 0) firstMs = run.totalMs;
            if (best == null || run.totalMs < best.totalMs) best = run;
        }
        Parameterizer par = best.par;
        double[] uv = best.uv;
        Untangler.Result untangled = best.untangled;
        MappingQuality q = MappingQualityMeter.measure(p, mesh.triangles(), uv, new int[0], new double[0], 1, 1);
        Parameterizer.PrecomputeTimes t = par.lastPrecomputeTimes();
        double solveMs = best.solveMs, untangleMs = best.untangleMs;
        ObjectNode m = new ObjectMapper().createObjectNode();
        m.put("mesh", file.toString());
        m.put("vertices", mesh.vertexCount());
        m.put("triangles", mesh.triangleCount());
        m.put("unknowns", par.unknownCount());
        m.put("weights", kind.toString());
        m.put("ordering", par.solverInUse() == SolverKind.MULTIGRID ? "none" : a.get("ordering", "nested-dissection"));
        m.put("boundaryVertices", pinned.length);
        m.put("weightsMs", round(t.weightsMs()));
        m.put("orderingMs", round(t.orderingMs()));
        m.put("factorMs", round(t.factorMs()));
        m.put("solveMs", round(solveMs));
        m.put("untangleMs", round(untangleMs));
        m.put("totalMs", round(best.totalMs));
        m.put("cpuMs", round(cpuMs));
        m.put("runs", repeat);
        m.put("firstTotalMs", round(firstMs));
        m.put("factorNonZeros", par.factorNonZeros());
        m.put("solver", par.solverInUse() == SolverKind.MULTIGRID ? "multigrid" : "direct");
        m.put("iterations", par.lastSolve().iterations());
        m.put("relativeResidual", par.lastSolve().relativeResidual());
        m.put("flips", q.flippedTriangles());
        m.put("degenerate", q.degenerateTriangles());
        m.put("stretchL2", q.stretchL2());
        m.put("stretchLInf", q.stretchLInf());
        if (untangled != null) m.put("foldFree", untangled.foldFree());
        Mesh result = mesh.copy();
        result.setTexCoords(uv, mesh.triangles().clone());
        write(outFile, result);
        if (metricsFile != null) {
            try {
                AtomicFiles.write(metricsFile, (m.toPrettyString() + "\n").getBytes(StandardCharsets.UTF_8), false);
            } catch (IOException e) {
                throw new CliException(metricsFile + ": cannot write: " + e.getMessage(), 1);
            }
        }
        out.println(String.format(Locale.ROOT, "%s: %d vertices, %d unknowns; weights %.1f ms, ordering %.1f ms, factor %.1f ms,"
                + " solve %.1f ms, untangle %.1f ms; flips %d, stretch L2 %.4f", file, mesh.vertexCount(), par.unknownCount(),
                t.weightsMs(), t.orderingMs(), t.factorMs(), solveMs, untangleMs, q.flippedTriangles(), q.stretchL2()));
        return 0;
    }

    /** One flattening: its parameterizer (stage times), UVs, untangle result and times. */
    private record Run(Parameterizer par, double[] uv, Untangler.Result untangled, double solveMs, double untangleMs, double totalMs) {}

    private static Run flattenOnce(Path file, double[] p, Mesh mesh, MeshRegion region, int[] pinned, double[] circle, WeightKind kind,
            Parameterizer.OrderingKind ordering, SolverKind solver, double tolerance, boolean untangle) throws CliException {
        long start = System.nanoTime();
        Parameterizer par = new Parameterizer(ordering).weights(kind).solver(solver, tolerance);
        try {
            par.precompute(p, region, pinned);
        } catch (IllegalStateException e) {
            throw new CliException(file + ": cannot flatten (" + e.getMessage()
                    + "; every connected part needs a vertex on the pinned loop)", 1);
        }
        double[] uv = new double[2 * mesh.vertexCount()];
        long s0 = System.nanoTime();
        par.solve(circle, uv);
        long s1 = System.nanoTime();
        Untangler.Result untangled = null;
        if (untangle) {
            boolean[] pin = new boolean[mesh.vertexCount()];
            for (int v : pinned) pin[v] = true;
            untangled = Untangler.precompute(p, mesh.triangles(), pin).solve(uv);
        }
        long s2 = System.nanoTime();
        return new Run(par, uv, untangled, (s1 - s0) / 1e6, (s2 - s1) / 1e6, (s2 - start) / 1e6);
    }

    private static void write(Path outFile, Mesh result) throws CliException {
        try {
            FiniteValues.require(result, outFile.toString());
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
        try {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            ObjWriter.writeObj(result, bytes, null, null);
            AtomicFiles.write(outFile, bytes.toByteArray(), false);
        } catch (IOException e) {
            throw new CliException(outFile + ": cannot write: " + e.getMessage(), 1);
        }
    }

    /** CPU time of the whole process, every thread (the JIT's and the collector's too), in nanoseconds. */
    private static long processCpuNanos() {
        java.lang.management.OperatingSystemMXBean os = java.lang.management.ManagementFactory.getOperatingSystemMXBean();
        return os instanceof com.sun.management.OperatingSystemMXBean sun ? sun.getProcessCpuTime() : 0;
    }

    private static double round(double ms) {
        return Math.round(ms * 1000) / 1000.0;
    }

    private static WeightKind weights(String name) throws CliException {
        switch (name) {
            case "mean-value": return WeightKind.MEAN_VALUE;
            case "shape-preserving": return WeightKind.SHAPE_PRESERVING;
            case "uniform": return WeightKind.UNIFORM;
            default: throw new CliException("--weights must be mean-value, shape-preserving or uniform, got '" + name + "'");
        }
    }

    private static Parameterizer.OrderingKind ordering(String name) throws CliException {
        switch (name) {
            case "minimum-degree": return Parameterizer.OrderingKind.MINIMUM_DEGREE;
            case "nested-dissection": return Parameterizer.OrderingKind.NESTED_DISSECTION;
            case "rcm": return Parameterizer.OrderingKind.REVERSE_CUTHILL_MCKEE;
            case "natural": return Parameterizer.OrderingKind.NATURAL;
            default: throw new CliException("--ordering must be minimum-degree, nested-dissection, rcm or natural, got '" + name + "'");
        }
    }

    private static SolverKind solver(String name) throws CliException {
        switch (name) {
            case "direct": return SolverKind.DIRECT;
            case "multigrid": return SolverKind.MULTIGRID;
            default: throw new CliException("--solver must be auto, direct or multigrid, got '" + name + "'");
        }
    }

    private static double tolerance(String text) throws CliException {
        try {
            double t = Double.parseDouble(text.trim());
            if (!(t > 0 && t < 1)) throw new NumberFormatException();
            return t;
        } catch (NumberFormatException e) {
            throw new CliException("--tolerance must be a number between 0 and 1, got '" + text + "'");
        }
    }

    private static int loopIndex(String boundary) throws CliException {
        if (boundary.equals("longest")) return -1;
        try {
            int n = Integer.parseInt(boundary.trim());
            if (n < 0) throw new NumberFormatException();
            return n;
        } catch (NumberFormatException e) {
            throw new CliException("--boundary must be longest or a loop number 0, 1, ..., got '" + boundary + "'");
        }
    }
}
