package org.facefit.ui;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Set;
import org.facefit.mesh.io.MeshIO;

/** Which files the window opens as meshes and which as textures, by extension. */
final class FileKinds {
    static final Set<String> MESH = MeshIO.EXTENSIONS;
    static final Set<String> IMAGE = Set.of("png", "jpg", "jpeg", "bmp");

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
}
