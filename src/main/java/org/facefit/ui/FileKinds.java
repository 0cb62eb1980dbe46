package org.facefit.ui;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import org.facefit.mesh.io.MeshIO;

/**
 * Which files the window opens as meshes, photos (textures) or projects: by extension, and for a
 * file whose extension says nothing, by its first bytes (PNG, JPEG and BMP signatures, a JSON
 * object, or a mesh format that {@link MeshIO#sniff} recognises).
 */
final class FileKinds {
    static final Set<String> MESH = MeshIO.EXTENSIONS;
    static final Set<String> IMAGE = Set.of("png", "jpg", "jpeg", "bmp");

    /** What a file is to the window. */
    enum Kind { MESH, IMAGE, PROJECT, UNKNOWN }

    private FileKinds() {
    }

    static String extension(Path p) {
        String n = p.getFileName() == null ? "" : p.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return dot < 0 ? "" : n.substring(dot + 1).toLowerCase(Locale.ROOT);
    }

    static boolean isMesh(Path p) { return MESH.contains(extension(p)); }
    static boolean isImage(Path p) { return IMAGE.contains(extension(p)); }
    /** A project file: {@code .facefit.json} or any {@code .json}. */
    static boolean isProject(Path p) { return "json".equals(extension(p)); }

    /** The kind by extension, else by content; UNKNOWN for an unreadable or unrecognised file. */
    static Kind kind(Path p) {
        if (isMesh(p)) return Kind.MESH;
        if (isImage(p)) return Kind.IMAGE;
        if (isProject(p)) return Kind.PROJECT;
        byte[] head = new byte[16];
        int n;
        try (InputStream in = Files.newInputStream(p)) {
            n = in.readNBytes(head, 0, head.length);
        } catch (IOException | RuntimeException e) {
            return Kind.UNKNOWN;
        }
        if (n >= 8 && (head[0] & 0xff) == 0x89 && head[1] == 'P' && head[2] == 'N' && head[3] == 'G') return Kind.IMAGE;
        if (n >= 3 && (head[0] & 0xff) == 0xff && (head[1] & 0xff) == 0xd8 && (head[2] & 0xff) == 0xff) return Kind.IMAGE;
        if (n >= 2 && head[0] == 'B' && head[1] == 'M') return Kind.IMAGE;
        for (int i = 0; i < n; i++) {
            if (Character.isWhitespace(head[i])) continue;
            if (head[i] == '{' && !startsWithGltfJson(p)) return Kind.PROJECT;
            break;
        }
        try {
            return MeshIO.sniff(p) != null ? Kind.MESH : Kind.UNKNOWN;
        } catch (IOException | RuntimeException e) {
            return Kind.UNKNOWN;
        }
    }

    /** A .gltf is JSON too: it names an {@code "asset"} with a glTF version near its top. */
    private static boolean startsWithGltfJson(Path p) {
        try (InputStream in = Files.newInputStream(p)) {
            String s = new String(in.readNBytes(4096), java.nio.charset.StandardCharsets.UTF_8);
            return s.contains("\"asset\"") && s.contains("\"version\"") && !s.contains("\"correspondences\"");
        } catch (IOException e) {
            return false;
        }
    }
}
