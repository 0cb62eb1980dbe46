package org.facefit.mesh.io;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.facefit.mesh.Mesh;

/**
 * Reading and writing meshes by file name: the one entry point for the application.
 *
 * <p>Reading sniffs the content first (a file whose first line is {@code ply} is PLY, whatever its
 * name), then goes by extension ({@code .obj}, {@code .ply}). Writing goes by extension: {@code .obj}
 * (with an MTL when the mesh has materials), {@code .ply} (binary little endian). All writes are atomic.
 */
public final class MeshIO {
    private MeshIO() {
    }

    public static Mesh read(Path file) throws IOException {
        return readWithWarnings(file).mesh();
    }

    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        if (isPly(file)) return PlyReader.readWithWarnings(file);
        String ext = extension(file);
        return switch (ext) {
            case "obj" -> ObjReader.readWithWarnings(file);
            case "ply" -> PlyReader.readWithWarnings(file); // reports what is wrong with its first line
            default -> throw MeshFormatException.inFile(MeshFormatException.name(file),
                    "unknown mesh format '." + ext + "' (expected .obj or .ply)");
        };
    }

    private static boolean isPly(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            byte[] b = in.readNBytes(5);
            return b.length >= 4 && b[0] == 'p' && b[1] == 'l' && b[2] == 'y' && (b[3] == '\n' || b[3] == '\r' || b[3] == ' ');
        }
    }

    static String extension(Path file) {
        Path n = file.getFileName();
        String s = n == null ? "" : n.toString();
        int dot = s.lastIndexOf('.');
        return dot < 0 ? "" : s.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    /** Writes by extension: .obj or .ply (binary little endian). */
    public static void write(Mesh mesh, Path file) throws IOException {
        switch (extension(file)) {
            case "obj" -> ObjWriter.write(mesh, file, null);
            case "ply" -> PlyWriter.write(mesh, file, PlyWriter.Encoding.BINARY_LITTLE_ENDIAN);
            default -> throw new IOException(file + ": unknown mesh format (use .obj or .ply)");
        }
    }

    /** Writes an OBJ plus an MTL whose material refers to {@code textureFileName} (relative to the OBJ folder). */
    public static void writeObj(Mesh mesh, Path objPath, String textureFileName) throws IOException {
        ObjWriter.write(mesh, objPath, textureFileName);
    }
}
