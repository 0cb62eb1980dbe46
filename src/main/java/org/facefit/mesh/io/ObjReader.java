package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import org.facefit.mesh.Mesh;

/**
 * Reads Wavefront OBJ as a stream: bytes go through a tokenizer ({@link ObjLexer}) straight into
 * growable primitive arrays, so reading needs about the memory of the resulting mesh, whatever the
 * file size.
 *
 * <p>Understood statements:
 * <ul>
 *   <li>{@code v x y z [w]} (w ignored) and {@code v x y z r g b [a]} (per-vertex colour in 0–1, kept
 *       when every vertex has one, alpha ignored);</li>
 *   <li>{@code vt u [v [w]]} (w ignored), {@code vn x y z};</li>
 *   <li>{@code f} with every corner form {@code v}, {@code v/vt}, {@code v//vn}, {@code v/vt/vn}, with
 *       1-based or negative (relative to the end of the list so far) indices; polygons of any size are
 *       triangulated by {@link Triangulator} (fan if convex, ear clipping in the best-fit plane if not),
 *       and every triangle remembers its source face ({@link Mesh#triangleSourceFaces()});</li>
 *   <li>{@code o}, {@code g} (group name), {@code usemtl} (material), together forming
 *       {@link Mesh.Group}s; {@code mtllib} (read with {@link MtlReader} when reading from a file);
 *       {@code s} and other statements (l, p, curves) are skipped, unknown ones with a warning.</li>
 * </ul>
 * Lexical rules: UTF-8 (a byte order mark is skipped with a warning; UTF-16 with a byte order mark is
 * decoded, with a warning), CR, LF or CRLF, {@code #} comments, blank lines, a trailing backslash
 * continues a statement on the next line.
 *
 * <p>Decisions on doubtful input:
 * <ul>
 *   <li>Within one face, all corners must have the same form: a face whose corners mix with and without
 *       texture coordinates (or normals) is an error, as the OBJ specification requires.</li>
 *   <li>Across faces: if some faces have texture coordinates and others none, the texture coordinates
 *       are dropped with a warning (the mesh type holds UVs for all corners or none); likewise normals
 *       and vertex colours.</li>
 *   <li>Warnings, where FaceFit can do without what is wrong (docs/mesh-formats.md): texture-coordinate
 *       or normal indices that point past their lists drop that attribute; a material library that
 *       cannot be read is skipped.</li>
 *   <li>Errors, each naming file, line and problem ({@link MeshFormatException}): non-numbers, NaN or
 *       infinite values, vertex indices 0 or out of range, faces with fewer than 3 corners, no geometry
 *       at all (a file of vertices only is a point cloud: read, with a warning), statements over
 *       {@link ObjLexer#MAX_STATEMENT} bytes, binary data.</li>
 * </ul>
 */
public final class ObjReader {
    /** At most this many individual warnings are kept; further ones are counted. */
    static final int MAX_WARNINGS = 50;

    private ObjReader() {
    }

    /** Reads an OBJ file (and the MTL files it names); warnings are dropped. */
    public static Mesh read(Path file) throws IOException {
        return readWithWarnings(file).mesh();
    }

    /** Reads OBJ from a stream; {@code name} appears in messages. MTL files are not looked up. */
    public static Mesh read(InputStream in, String name) throws IOException {
        return readWithWarnings(in, name, null).mesh();
    }

    /** Reads an OBJ file and the MTL files it names (relative to its folder), with warnings. */
    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        try (InputStream in = new BufferedInputStream(InputFiles.newInputStream(file), 1 << 16)) {
            Path dir = file.toAbsolutePath().getParent();
            return readWithWarnings(in, MeshFormatException.name(file), dir);
        }
    }

    /**
     * Reads OBJ from a stream (not closed). {@code mtlFolder}: where {@code mtllib} files are looked
     * up, or {@code null} to skip them (materials named by {@code usemtl} are then kept by name).
     */
    public static MeshReadResult readWithWarnings(InputStream in, String name, Path mtlFolder) throws IOException {
        return new ObjParser(in, name, mtlFolder).parse();
    }
}
