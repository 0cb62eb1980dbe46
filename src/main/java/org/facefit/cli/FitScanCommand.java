package org.facefit.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.facefit.files.AtomicFiles;
import org.facefit.files.FileGroup;
import org.facefit.data.EmbeddedData;
import org.facefit.fit.HeadScanFit;
import org.facefit.fit.ScanLandmarks;
import org.facefit.fit.Icp;
import org.facefit.fit.ScaledRigid;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.scanner.PointCloudFiles;
import org.facefit.scanner.ScanAssembler;
import org.facefit.scanner.ScanStore;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

/** {@code ./facefit fit-scan}: scale the project's head to a scan (FaceFit paper §3). */
public final class FitScanCommand implements Command {
    @Override
    public String name() {
        return "fit-scan";
    }

    @Override
    public String summary() {
        return "scale the generic head to a scan (landmarks + ICP) and write a project using it";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit fit-scan --scan DIR --out P2.json [options]
                Fits the project's head to the scan's point cloud: an initial similarity from landmarks (or bounding
                boxes), then ICP with outlier rejection. Writes P2.json whose mesh is the fitted head and whose texture
                is the scan's face region, plus P2-fitted.obj and P2-scan-fit.json (transform and residuals).
                  --scan DIR           a folder from './facefit scan' or './facefit scan-import' (uses DIR/points.ply, DIR/face.png)
                  --project P.json     the project whose head to fit (default: the embedded default project)
                  --out P2.json        the project to write
                  --landmarks L.json   scan-side landmarks, {"landmarks": {"prn": [x,y,z], ...}} in scan mm
                                       (e.g. from './facefit scanner-sim --landmarks-out'); default: DIR/landmarks.json if present
                  --anisotropic        also fit a scale per head axis (width, height, depth)
                  --unit-mm U          mm per head unit (default 100: decimetres)
                  --trim F             fraction of closest pairs ICP keeps (default 0.9)
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("scan").option("project").option("out").option("landmarks").option("unit-mm")
                .option("trim").flag("anisotropic").parse(argList);
        Path dir = Path.of(a.require("scan"));
        Path outFile = Path.of(a.require("out"));
        double unitMm = a.doubleValue("unit-mm", 100);
        double trim = a.doubleValue("trim", 0.9);
        if (!(trim > 0 && trim <= 1)) throw new CliException("--trim must be in (0, 1], got " + trim);
        try {
            Path ply = dir.resolve("points.ply");
            // a partial raw scan beside a points.ply: the points are not of this scan
            ScanStore store = ScanStore.exists(dir) ? ScanStore.open(dir) : null;
            if (store != null && store.missingSteps().length > 0) {
                throw new CliException("the scan in " + dir + " is partial (" + store.completeCount() + " of "
                        + store.steps() + " steps); complete it with './facefit scan --resume'", 1);
            }
            if (!Files.exists(ply)) {
                if (store == null) throw new CliException(dir + " holds no scan (no points.ply, no manifest.json)", 1);
                ScanAssembler.writeAll(ScanAssembler.assemble(store), dir);
            }
            double[] points = PointCloudFiles.read(ply);
            if (points.length < 30) throw new CliException(ply + " has only " + points.length / 3 + " points", 1);
            Project project = a.path("project") == null ? Project.defaultProject() : ProjectIO.read(a.path("project"));
            Mesh head = Project.isEmbedded(project.meshSource()) ? EmbeddedData.genericHead() : MeshIO.read(project.resolve(project.meshSource()));
            Path lmFile = a.path("landmarks");
            if (lmFile == null && Files.exists(dir.resolve("landmarks.json"))) lmFile = dir.resolve("landmarks.json");
            Map<String, double[]> landmarks = null;
            if (lmFile != null) {
                if (head.vertexCount() != EmbeddedData.genericHead().vertexCount()) {
                    err.println("fit-scan: the head is not the embedded one, its landmark ids are unknown: starting from bounding boxes");
                } else {
                    landmarks = ScanLandmarks.read(lmFile);
                }
            }
            Icp.Config cfg = new Icp.Config(Icp.Mode.SIMILARITY, Icp.Config.DEFAULT.maxIterations(), Icp.Config.DEFAULT.tolerance(),
                    Icp.Config.DEFAULT.outlierFactor(), trim);
            HeadScanFit.Result r = HeadScanFit.fit(head, points, landmarks, a.has("anisotropic"), cfg, unitMm);

            String stem = outFile.getFileName().toString().replaceFirst("\\.json$", "");
            Path parent = outFile.toAbsolutePath().getParent();
            Path objFile = parent.resolve(stem + "-fitted.obj");
            Path fitFile = parent.resolve(stem + "-scan-fit.json");
            Path face = dir.resolve("face.png").toAbsolutePath();
            try (FileGroup group = FileGroup.begin(parent, outFile.getFileName().toString())) {
                MeshIO.write(r.fitted(), group.file(objFile.getFileName().toString()));
                writeTransform(r, unitMm, dir, group.file(fitFile.getFileName().toString()));
                project.setMeshSource(objFile.getFileName().toString());
                if (Files.exists(face)) {
                    project.setTextureSource(parent.relativize(face).toString());
                    // the scanner's 360° texture shows the whole head: render it as it is
                    project.setMapping(project.mapping().withFillOutside("off"));
                }
                ProjectIO.write(project, group.file(outFile.getFileName().toString()));
                group.commit(outFile.getFileName().toString());
            }
            double[] s = r.transform().scale();
            out.printf("fit-scan: %s init, %d ICP iterations; scale %.4f %.4f %.4f (x%.1f = mm per head unit); "
                            + "residuals rms %.2f mm, median %.2f mm, max %.2f mm, inliers %.0f%%%n",
                    r.initialisation(), r.iterations(), s[0] / unitMm, s[1] / unitMm, s[2] / unitMm, unitMm,
                    r.residuals().rms(), r.residuals().median(), r.residuals().max(), 100 * r.residuals().inlierFraction());
            out.println("fit-scan: wrote " + outFile + ", " + objFile.getFileName() + ", " + fitFile.getFileName());
            if (!project.correspondences().isEmpty()) {
                err.println("fit-scan: note: the project's texture points refer to the old texture; re-pick them on " + face.getFileName());
            }
            return 0;
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        } catch (IllegalArgumentException e) {
            throw new CliException(e.getMessage(), 1);
        }
    }

    private static void writeTransform(HeadScanFit.Result r, double unitMm, Path scanDir, Path file) throws IOException {
        ObjectMapper json = new ObjectMapper();
        ObjectNode n = json.createObjectNode();
        n.put("format", "facefit-scan-fit").put("version", 1).put("scan", scanDir.toAbsolutePath().toString())
                .put("maps", "head units -> scan mm: x' = R diag(scale) x + translation").put("unitMm", unitMm)
                .put("initialisation", r.initialisation()).put("iterations", r.iterations());
        putTransform(n.putObject("transform"), r.transform());
        putTransform(n.putObject("initial"), r.initial());
        n.putObject("residualsMm").put("rms", r.residuals().rms()).put("median", r.residuals().median())
                .put("max", r.residuals().max()).put("inlierFraction", r.residuals().inlierFraction()).put("vertices", r.residuals().count());
        AtomicFiles.write(file, json.writerWithDefaultPrettyPrinter().writeValueAsBytes(n), true);
    }

    private static void putTransform(ObjectNode n, ScaledRigid t) {
        ArrayNode m = n.putArray("matrix4RowMajor");
        for (double v : t.matrix4()) m.add(v);
        ArrayNode r = n.putArray("rotation");
        for (double v : t.rotation()) r.add(v);
        ArrayNode s = n.putArray("scale");
        for (double v : t.scale()) s.add(v);
        ArrayNode tr = n.putArray("translation");
        for (double v : t.translation()) tr.add(v);
    }
}
