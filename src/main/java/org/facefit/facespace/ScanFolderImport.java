package org.facefit.facespace;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Stream;
import org.facefit.fit.ScanLandmarks;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;

/**
 * Imports a folder of face meshes (OBJ, PLY) as faces in the reference topology. A mesh with a
 * landmark file beside it ({@code NAME.landmarks.json}, the {@link ScanLandmarks} format, in the
 * mesh's units) is aligned by {@link ScanAligner}; a mesh without one must already have the
 * reference's vertex count, and is rigidly aligned ({@link RigidAlignment}). A mesh that cannot be
 * used is rejected with a one-line reason; the rest go on.
 */
public final class ScanFolderImport {
    /**
     * The outcome.
     *
     * @param faces    the accepted faces, whole-face positions
     * @param accepted one line per accepted file (residuals)
     * @param rejected one line per rejected file (file: reason)
     */
    public record Result(List<double[]> faces, List<String> accepted, List<String> rejected) {
    }

    private ScanFolderImport() {
    }

    /** Imports every OBJ and PLY of the folder, in name order. */
    public static Result run(Path dir, ReferenceModel reference, double lambda) throws IOException {
        if (!Files.isDirectory(dir)) throw new IOException(dir + ": not a folder");
        List<Path> files;
        try (Stream<Path> s = Files.list(dir)) {
            files = s.filter(p -> {
                String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
                return Files.isRegularFile(p) && (n.endsWith(".obj") || n.endsWith(".ply"));
            }).sorted().toList();
        }
        if (files.isEmpty()) throw new IOException(dir + ": no OBJ or PLY files");
        ScanAligner aligner = new ScanAligner(reference, lambda);
        double[] ref = reference.mesh().positions();
        int[] face = Arrays.stream(FaceRegion.values()).flatMapToInt(r -> Arrays.stream(reference.region(r))).toArray();
        List<double[]> faces = new ArrayList<>();
        List<String> ok = new ArrayList<>(), bad = new ArrayList<>();
        for (Path f : files) {
            String name = f.getFileName().toString();
            Path lm = f.resolveSibling(name.substring(0, name.lastIndexOf('.')) + ".landmarks.json");
            try {
                Mesh mesh = MeshIO.read(f);
                if (Files.isRegularFile(lm)) {
                    Map<String, double[]> landmarks = ScanLandmarks.read(lm);
                    ScanAligner.Result r = aligner.align(mesh, landmarks);
                    faces.add(r.positions());
                    ok.add(String.format(Locale.ROOT, "%s: aligned on %d landmarks, distance to the scan mean %.4g, max %.4g", f,
                            r.landmarks().size(), r.meanResidual(), r.maxResidual()));
                } else {
                    if (mesh.vertexCount() != reference.mesh().vertexCount()) {
                        throw new IllegalArgumentException("has " + mesh.vertexCount() + " vertices, the reference "
                                + reference.mesh().vertexCount()
                                + ", and no landmark file " + lm.getFileName());
                    }
                    double[] p = mesh.positions().clone();
                    for (double x : p) if (!Double.isFinite(x)) throw new IllegalArgumentException("has NaN or infinite coordinates");
                    RigidAlignment.alignInPlace(p, ref, face);
                    faces.add(p);
                    ok.add(f + ": reference topology, rigidly aligned");
                }
            } catch (IOException | IllegalArgumentException e) {
                String m = e.getMessage() == null ? e.toString() : e.getMessage();
                bad.add(m.startsWith(f.toString()) || m.startsWith(lm.toString()) ? m : f + ": " + m);
            }
        }
        return new Result(faces, ok, bad);
    }
}
