package org.facefit.mesh.io;

import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * A mesh read from a file plus the warnings about what was read but not kept (texture coordinates
 * dropped because some faces lack them, unknown statements skipped, a missing MTL file, …), each a
 * one-line message naming the file (and line, where there is one).
 */
public record MeshReadResult(Mesh mesh, List<String> warnings) {
    public MeshReadResult {
        warnings = List.copyOf(warnings);
    }
}
