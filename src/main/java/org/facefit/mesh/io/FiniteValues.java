package org.facefit.mesh.io;

import java.io.IOException;
import org.facefit.mesh.Mesh;

/**
 * The guard every mesh writer passes before it writes a byte: a position, texture coordinate,
 * normal or vertex colour that is NaN or infinite is refused with one line naming the element, so
 * no such value reaches a written file (and the target, written atomically, stays as it was).
 */
public final class FiniteValues {
    private FiniteValues() {
    }

    /** @param where the file (or stream) being written, for the message */
    public static void require(Mesh mesh, String where) throws IOException {
        check(mesh.positions(), 3, where, "vertex");
        if (mesh.hasTexCoords()) check(mesh.texCoords(), 2, where, "texture coordinate (vt)");
        if (mesh.hasNormals()) check(mesh.normals(), 3, where, "normal (vn)");
        if (mesh.hasVertexColors()) check(mesh.vertexColors(), 3, where, "colour of vertex");
    }

    private static void check(double[] values, int dim, String where, String element) throws IOException {
        for (int i = 0; i < values.length; i++) {
            if (!Double.isFinite(values[i])) {
                throw new IOException(where + ": not written: " + element + " " + (i / dim + 1) + " has the value " + values[i]
                        + " (component " + (i % dim + 1) + " of " + dim + "; numbered from 1 as in OBJ)");
            }
        }
    }
}
