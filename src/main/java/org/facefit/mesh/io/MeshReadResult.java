package org.facefit.mesh.io;

import boofcv.struct.image.InterleavedU8;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * A mesh read from a file plus the warnings about what was read but not kept (texture coordinates
 * dropped because some faces lack them or point past their list, unknown statements skipped, a
 * missing or broken MTL file, …), each a one-line message naming the file (and line, where there is
 * one), and the texture the file carries inside it (a glTF base-colour image), or null.
 */
public record MeshReadResult(Mesh mesh, List<String> warnings, InterleavedU8 texture) {
    public MeshReadResult {
        warnings = List.copyOf(warnings);
    }

    /** A result without an embedded texture. */
    public MeshReadResult(Mesh mesh, List<String> warnings) {
        this(mesh, warnings, null);
    }
}
