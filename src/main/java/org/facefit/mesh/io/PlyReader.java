package org.facefit.mesh.io;

import org.facefit.files.InputFiles;
import java.io.IOException;
import java.io.InputStream;
import java.nio.channels.Channels;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.mesh.Mesh;

/**
 * Reads Stanford PLY (ascii, binary_little_endian, binary_big_endian) as a stream through a 64 KiB
 * buffer ({@link ByteSource}), never holding the file in memory.
 *
 * <p>From the {@code vertex} element: {@code x y z} (required), optional normals {@code nx ny nz},
 * texture coordinates ({@code s t}, {@code u v}, {@code texture_u texture_v} or {@code texture_s
 * texture_t}) and colours {@code red green blue [alpha]} (integer types scaled by their maximum to
 * 0–1, floats taken as 0–1, alpha ignored). From the {@code face} element: the
 * {@code vertex_indices} (or {@code vertex_index}) list of any count and index type, triangulated by
 * {@link Triangulator}; an optional per-corner {@code texcoord} list (u v pairs, as MeshLab writes)
 * becomes per-corner texture coordinates. Every other element and property (including lists) is
 * skipped. A file without faces is a point cloud: a mesh with no triangles (with a warning); a file
 * with neither vertices nor faces is an error. Header lines that are no PLY keyword are skipped with a
 * warning: exporters write free text without {@code comment} (Blender 2.47: "Created by Blender3D
 * 247 - …").
 *
 * <p>Types: char, uchar, short, ushort, int, uint, float, double and the aliases int8, uint8, int16,
 * uint16, int32, uint32, float32, float64. Errors ({@link MeshFormatException}) name the line of the
 * header or of ascii data, or the byte offset of binary data.
 */
public final class PlyReader {
    /** Longest header accepted, in bytes; more means this is not a PLY header. */
    static final int MAX_HEADER = 1 << 20;
    /** Most corners accepted in one face (as for OBJ statements). */
    static final int MAX_FACE_CORNERS = 1 << 15;
    /** Longest list accepted in a skipped property. */
    static final long MAX_LIST = 1L << 24;

    private PlyReader() {
    }

    public static Mesh read(Path file) throws IOException {
        return readWithWarnings(file).mesh();
    }

    public static Mesh read(InputStream in, String name) throws IOException {
        return readWithWarnings(in, name).mesh();
    }

    public static MeshReadResult readWithWarnings(Path file) throws IOException {
        try (FileChannel ch = InputFiles.openChannel(file)) {
            return new PlyParser(ch, MeshFormatException.name(file), ch.size()).parse();
        }
    }

    /** Reads PLY from a stream (not closed); {@code name} appears in messages. */
    public static MeshReadResult readWithWarnings(InputStream in, String name) throws IOException {
        return new PlyParser(Channels.newChannel(in), name, -1).parse();
    }

    enum Type {
        INT8(1, true), UINT8(1, true), INT16(2, true), UINT16(2, true), INT32(4, true), UINT32(4, true),
        FLOAT32(4, false), FLOAT64(8, false);

        final int size;
        final boolean integer;

        Type(int size, boolean integer) {
            this.size = size;
            this.integer = integer;
        }

        static Type parse(String s) {
            return switch (s) {
                case "char", "int8" -> INT8;
                case "uchar", "uint8" -> UINT8;
                case "short", "int16" -> INT16;
                case "ushort", "uint16" -> UINT16;
                case "int", "int32" -> INT32;
                case "uint", "uint32" -> UINT32;
                case "float", "float32" -> FLOAT32;
                case "double", "float64" -> FLOAT64;
                default -> null;
            };
        }

        /** Largest value, used to scale integer colours to 0–1. */
        double max() {
            return switch (this) {
                case INT8 -> 127;
                case UINT8 -> 255;
                case INT16 -> 32767;
                case UINT16 -> 65535;
                case INT32 -> Integer.MAX_VALUE;
                case UINT32 -> 4294967295.0;
                default -> 1;
            };
        }
    }

    /** A property: a scalar, or a list (countType != null). */
    record Property(String name, Type type, Type countType) {
        boolean isList() { return countType != null; }
    }

    /** An element declared in the header. */
    static final class Element {
        final String name;
        final long count;
        final long line;
        final List<Property> properties = new ArrayList<>();

        Element(String name, long count, long line) {
            this.name = name;
            this.count = count;
            this.line = line;
        }
    }
}
