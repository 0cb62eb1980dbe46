package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.MeshValidation;

/**
 * Reading and writing meshes by file: the one entry point for the application, the commands and
 * project files.
 *
 * <p>Reading goes by content first, whatever the name ({@link #sniff}): {@code ply} on the first line
 * is PLY, the magic {@code glTF} is binary glTF, a size of exactly 84 + 50 × (count at byte 80) is
 * binary STL, a JSON object is glTF, {@code solid} is ASCII STL. Then by extension ({@code .obj},
 * {@code .ply}, {@code .stl}, {@code .gltf}, {@code .glb}), so that a damaged file is reported by its
 * own reader; a file with another extension is read as OBJ when its first statement is an OBJ one.
 * What each reader keeps and warns about: docs/mesh-formats.md.
 *
 * <p>Writing goes by extension: {@code .obj} (with an MTL when the mesh has materials), {@code .ply}
 * (binary little endian), {@code .stl} (binary), {@code .glb} (binary glTF). All writes are atomic.
 */
public final class MeshIO {
    /** The formats read, by the name of their usual extension. */
    public enum Format { OBJ, PLY, STL, GLTF, GLB }

    /** Extensions of the files {@link #read} understands. */
    public static final Set<String> EXTENSIONS = Set.of("obj", "ply", "stl", "gltf", "glb");

    private static final Set<String> OBJ_KEYWORDS = Set.of("v", "vt", "vn", "f", "o", "g", "s", "mtllib", "usemtl", "#");

    private MeshIO() {
    }

    public static Mesh read(Path file) throws IOException {
        return readWithWarnings(file).mesh();
    }

    /**
     * Reads a mesh to use it (map, render, fit): one with a NaN, infinite or absurd coordinate
     * ({@link MeshValidation#firstUnusableVertex}) is refused with the vertex named.
     */
    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        MeshReadResult r = readAsStored(file);
        Mesh m = r.mesh();
        int v = MeshValidation.firstUnusableVertex(m);
        if (v >= 0) {
            double[] x = m.positions();
            throw MeshFormatException.inFile(MeshFormatException.name(file), "vertex " + (v + 1) + " has the coordinates ("
                    + x[3 * v] + ", " + x[3 * v + 1] + ", " + x[3 * v + 2] + "): NaN, infinite or beyond ±"
                    + MeshValidation.MAX_COORDINATE + "; './facefit info' lists every such vertex");
        }
        return r;
    }

    /** Reads a mesh as stored, whatever its coordinates (to inspect it: {@code info}). */
    public static MeshReadResult readAsStored(Path file) throws IOException {
        Format f = sniff(file);
        if (f == null) {
            String ext = extension(file);
            throw MeshFormatException.inFile(MeshFormatException.name(file),
                    "unknown mesh format '." + ext + "' (expected .obj, .ply, .stl, .gltf or .glb)");
        }
        return switch (f) {
            case OBJ -> ObjReader.readWithWarnings(file);
            case PLY -> PlyReader.readWithWarnings(file);
            case STL -> StlReader.readWithWarnings(file);
            case GLTF, GLB -> GltfReader.readWithWarnings(file);
        };
    }

    /** The format of a file by its content, then its extension; null when neither says. */
    public static Format sniff(Path file) throws IOException {
        byte[] head;
        long size;
        try (FileChannel ch = InputFiles.openChannel(file)) {
            size = ch.size();
            ByteBuffer b = ByteBuffer.allocate((int) Math.min(size, 512));
            while (b.hasRemaining() && ch.read(b) >= 0) {
                // fill the first bytes
            }
            head = b.array();
        }
        Format byContent = byContent(head, size);
        if (byContent != null) return byContent;
        return switch (extension(file)) {
            case "obj" -> Format.OBJ;
            case "ply" -> Format.PLY; // its reader says what is wrong with the first line
            case "stl" -> Format.STL;
            case "gltf" -> Format.GLTF;
            case "glb" -> Format.GLB;
            default -> looksLikeObj(head) ? Format.OBJ : null;
        };
    }

    static Format byContent(byte[] b, long size) {
        int n = b.length;
        if (n >= 4 && b[0] == 'p' && b[1] == 'l' && b[2] == 'y' && (b[3] == '\n' || b[3] == '\r' || b[3] == ' ')) return Format.PLY;
        if (n >= 4 && b[0] == 'g' && b[1] == 'l' && b[2] == 'T' && b[3] == 'F') return Format.GLB;
        if (n >= 84) {
            long count = ByteBuffer.wrap(b, 80, 4).order(ByteOrder.LITTLE_ENDIAN).getInt() & 0xFFFFFFFFL;
            if (StlReader.isBinarySize(size, count)) return Format.STL;
        }
        int i = firstText(b);
        if (i < n && b[i] == '{') return Format.GLTF;
        if (startsWith(b, i, "solid") && (i + 5 >= n || b[i + 5] <= ' ')) return Format.STL;
        return null;
    }

    /** Index of the first byte after a UTF-8 byte order mark and white space. */
    private static int firstText(byte[] b) {
        int i = b.length >= 3 && (b[0] & 0xFF) == 0xEF && (b[1] & 0xFF) == 0xBB && (b[2] & 0xFF) == 0xBF ? 3 : 0;
        while (i < b.length && (b[i] == ' ' || b[i] == '\t' || b[i] == '\r' || b[i] == '\n')) i++;
        return i;
    }

    private static boolean startsWith(byte[] b, int at, String s) {
        if (at + s.length() > b.length) return false;
        for (int k = 0; k < s.length(); k++) if (b[at + k] != s.charAt(k)) return false;
        return true;
    }

    private static boolean looksLikeObj(byte[] b) {
        int i = firstText(b), e = i;
        if (i < b.length && b[i] == '#') return true;
        while (e < b.length && b[e] > ' ') e++;
        return OBJ_KEYWORDS.contains(new String(b, i, e - i, StandardCharsets.US_ASCII));
    }

    static String extension(Path file) {
        Path n = file.getFileName();
        String s = n == null ? "" : n.toString();
        int dot = s.lastIndexOf('.');
        return dot < 0 ? "" : s.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    /** Writes by extension: .obj, .ply (binary little endian), .stl (binary) or .glb (untextured). */
    public static void write(Mesh mesh, Path file) throws IOException {
        switch (extension(file)) {
            case "obj" -> ObjWriter.write(mesh, file, null);
            case "ply" -> PlyWriter.write(mesh, file, PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
            case "stl" -> StlWriter.write(mesh, file);
            case "glb" -> GlbWriter.write(mesh, null, file);
            default -> throw new IOException(file + ": unknown mesh format (use .obj, .ply, .stl or .glb)");
        }
    }

    /** Writes an OBJ plus an MTL whose material refers to {@code textureFileName} (relative to the OBJ folder). */
    public static void writeObj(Mesh mesh, Path objPath, String textureFileName) throws IOException {
        ObjWriter.write(mesh, objPath, textureFileName);
    }

    /** Writes a binary glTF with one material whose base colour is {@code texture} (embedded PNG), or none if null. */
    public static void writeGlb(Mesh mesh, InterleavedU8 texture, Path file) throws IOException {
        GlbWriter.write(mesh, texture, file);
    }
}
