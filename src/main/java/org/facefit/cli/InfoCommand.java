package org.facefit.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.facefit.files.InputFiles;
import org.facefit.mesh.Bounds;
import org.facefit.mesh.Material;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshTopology;
import org.facefit.mesh.MeshValidation;
import org.facefit.mesh.ValidationReport;
import org.facefit.mesh.io.MeshFormatException;
import org.facefit.mesh.io.MeshIO;
import org.facefit.mesh.io.MeshReadResult;

/**
 * {@code ./facefit info MESH}: counts, groups, materials, bounds, boundary loops, components and
 * every problem {@link MeshValidation} finds. Exit 0 for a clean mesh, {@value #EXIT_PROBLEMS} when
 * problems were found, 1 for an unreadable file, 2 for bad arguments.
 */
public final class InfoCommand implements Command {
    /** Exit code when the mesh was read but has problems. */
    public static final int EXIT_PROBLEMS = 3;

    @Override
    public String name() {
        return "info";
    }

    @Override
    public String summary() {
        return "describe a mesh file and list its problems (exit 3 if any)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit info MESH

                Prints vertex, triangle, texture-coordinate and normal counts, groups and materials,
                bounds, boundary loops (count and lengths), connected components, and every problem
                found: NaN/Inf coordinates, non-manifold edges and vertices, unreferenced vertices,
                degenerate, zero-area and duplicate triangles, inconsistent orientation.

                MESH  an OBJ, PLY, STL, glTF (.gltf) or binary glTF (.glb) file, recognised by its
                      content; what could be read but not kept is listed as warnings, one a line
                      (docs/mesh-formats.md)

                Exit codes: 0 no problems, 3 problems found, 1 unreadable file, 2 bad arguments.
                """;
    }

    @Override
    public int run(List<String> args, PrintStream out, PrintStream err) throws CliException {
        List<String> files = new Args(name()).parse(args).positional();
        if (files.size() != 1) throw new CliException("needs exactly one mesh file, got " + files.size() + " (see ./facefit info --help)");
        Path file = Path.of(files.get(0));
        MeshReadResult read = read(file);
        Mesh mesh = read.mesh();
        MeshTopology topo = MeshTopology.of(mesh);
        ValidationReport report = MeshValidation.validate(mesh, topo, MeshValidation.DEFAULT_RELATIVE_AREA_TOLERANCE);
        print(file, mesh, report, out);
        out.println("warnings:    " + (read.warnings().isEmpty() ? "none" : read.warnings().size()));
        for (String w : read.warnings()) out.println("  warning: " + w);
        return report.isClean() ? 0 : EXIT_PROBLEMS;
    }

    static MeshReadResult read(Path file) throws CliException {
        try {
            return MeshIO.readAsStored(file);
        } catch (MeshFormatException e) {
            throw new CliException(e.getMessage(), 1);
        } catch (NoSuchFileException e) {
            throw new CliException(file + ": no such file", 1);
        } catch (InputFiles.NotRegularFileException e) {
            throw new CliException(e.getMessage(), 1);
        } catch (IOException e) {
            throw new CliException(file + ": cannot read: " + e.getMessage(), 1);
        }
    }

    private static void print(Path file, Mesh mesh, ValidationReport report, PrintStream out) {
        out.println("file:        " + file);
        out.println("vertices:    " + mesh.vertexCount());
        out.println("triangles:   " + mesh.triangleCount());
        out.println("edges:       " + report.edgeCount());
        out.println("uvs:         " + (mesh.hasTexCoords() ? mesh.texCoords().length / 2 + " (per corner)" : "none"));
        out.println("normals:     " + (mesh.hasNormals() ? mesh.normals().length / 3 + " (per corner)" : "none"));
        out.println("colours:     " + (mesh.hasVertexColors() ? "per vertex" : "none"));
        int[] perGroup = new int[mesh.groups().size()];
        for (int g : mesh.triangleGroups()) perGroup[g]++;
        out.println("groups:      " + mesh.groups().size());
        for (int g = 0; g < perGroup.length; g++) {
            Mesh.Group group = mesh.groups().get(g);
            out.println("  " + group.name() + (group.material() != null ? " [material " + group.material() + "]" : "") + ": " + perGroup[g] + " triangles");
        }
        out.println("materials:   " + mesh.materials().size());
        for (Material m : mesh.materials()) {
            out.println("  " + m.name() + (m.diffuseTexture() != null ? " (texture " + m.diffuseTexture() + ")" : ""));
        }
        Bounds b = Bounds.of(mesh);
        if (b.isEmpty()) {
            out.println("bounds:      none (no finite vertex)");
        } else {
            double[] c = b.centre();
            out.println("bounds:      " + b);
            out.println(String.format(Locale.ROOT, "  size %.6g x %.6g x %.6g, centre [%.6g, %.6g, %.6g], diagonal %.6g",
                    b.sizeX(), b.sizeY(), b.sizeZ(), c[0], c[1], c[2], b.diagonal()));
        }
        int[] loops = report.boundaryLoopLengths();
        StringBuilder sb = new StringBuilder().append(loops.length);
        if (loops.length > 0) {
            sb.append(" (vertices: ");
            for (int i = 0; i < loops.length; i++) sb.append(i > 0 ? ", " : "").append(loops[i]);
            sb.append(')');
        }
        out.println("boundary loops: " + sb);
        out.println("components:  " + report.componentCount());
        if (report.isClean()) {
            out.println("problems:    none");
        } else {
            out.println("problems:    " + report.problems().size() + (report.problems().size() == 1 ? " kind" : " kinds"));
            for (ValidationReport.Problem p : report.problems()) out.println("  " + p.describe());
        }
    }
}
