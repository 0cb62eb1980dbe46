package org.facefit.paint.job;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.facefit.facespace.ReferenceModel;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;

/**
 * The face a painting is for: a face with the reference face's topology (the standard face or a crafted one), whose
 * texture layout is the reference head's own UVs.
 *
 * @param name what the user named, for messages
 * @param mesh the reference mesh (its UVs) with the face's positions
 * @param reference the reference face (regions, landmarks)
 */
public record PaintFace(String name, Mesh mesh, ReferenceModel reference) {
    /** The file a {@code craft} output folder holds the crafted face in. */
    public static final String CRAFT_FACE = "face.obj";

    /** The standard face. */
    public static PaintFace standard() {
        ReferenceModel ref = ReferenceModel.embedded();
        return new PaintFace("standard face", ref.mesh().copy(), ref);
    }

    /** A face crafted from the standard face (Craft mode): its vertex positions, x0, y0, z0, x1, …, on the reference topology. */
    public static PaintFace crafted(double[] positions) {
        ReferenceModel ref = ReferenceModel.embedded();
        Mesh out = ref.mesh().copy();
        if (positions.length != out.positions().length) {
            throw new PaintInputException("crafted face: " + positions.length / 3 + " vertices, the reference face has " + out.vertexCount());
        }
        System.arraycopy(positions, 0, out.positions(), 0, positions.length);
        out.markPositionsChanged();
        return new PaintFace("crafted face", out, ref);
    }

    /** A face mesh file; it must have the reference face's vertices and triangles. */
    public static PaintFace read(Path file) throws IOException {
        return of(file.toString(), MeshIO.read(file));
    }

    /** The crafted face of a {@code ./facefit craft} output folder ({@value #CRAFT_FACE}). */
    public static PaintFace readCraft(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) throw new PaintInputException(dir + ": not a folder (--craft names a craft output folder)");
        Path f = dir.resolve(CRAFT_FACE);
        if (!Files.isRegularFile(f)) throw new PaintInputException(dir + ": no " + CRAFT_FACE + " in it (not a craft output folder)");
        return read(f);
    }

    /** Takes {@code m}'s positions onto the reference mesh; another topology is a {@link PaintInputException}. */
    public static PaintFace of(String name, Mesh m) {
        ReferenceModel ref = ReferenceModel.embedded();
        Mesh r = ref.mesh();
        if (m.vertexCount() != r.vertexCount() || !Arrays.equals(m.triangles(), r.triangles())) {
            throw new PaintInputException(name + ": " + m.vertexCount() + " vertices, " + m.triangleCount() + " triangles is not the"
                    + " reference face's topology (" + r.vertexCount() + " vertices, " + r.triangleCount()
                    + " triangles): paint a face crafted from the standard face");
        }
        Mesh out = r.copy();
        System.arraycopy(m.positions(), 0, out.positions(), 0, out.positions().length);
        out.markPositionsChanged();
        return new PaintFace(name, out, ref);
    }
}
