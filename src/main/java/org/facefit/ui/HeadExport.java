package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;

/**
 * The head as File → Export… writes it, by the target's extension: {@code .glb} (glTF 2.0 binary, the
 * texture embedded as PNG), {@code .ply} (binary PLY with the UVs, the texture beside it as
 * {@code NAME.png}) or {@code .obj} ({@link TexturedObjExport}). All writes are atomic.
 */
final class HeadExport {
    /** What Export… offers, with the extension each writes. */
    enum Format {
        GLB("glb", "glTF 2.0 binary with the texture (.glb)"),
        PLY("ply", "PLY with UVs (.ply + .png)"),
        OBJ("obj", "Textured OBJ (.obj + .mtl + .png)");

        final String extension;
        final String description;

        Format(String extension, String description) {
            this.extension = extension;
            this.description = description;
        }
    }

    private HeadExport() {
    }

    /** Writes {@code mesh} (with {@code texture} when it has UVs) to {@code target}; returns the files written. */
    static Path[] write(Mesh mesh, BufferedImage texture, Path target, Format format) throws IOException {
        boolean textured = texture != null && mesh.hasTexCoords();
        return switch (format) {
            case OBJ -> TexturedObjExport.write(mesh, texture, target);
            case GLB -> {
                MeshIO.writeGlb(mesh, textured ? ImageFiles.fromBufferedImage(texture) : null, target);
                yield new Path[] {target};
            }
            case PLY -> {
                MeshIO.write(mesh, target);
                if (!textured) yield new Path[] {target};
                String base = target.getFileName().toString().replaceFirst("(?i)\\.ply$", "");
                Path png = target.toAbsolutePath().resolveSibling(base + ".png");
                ImageFiles.writePng(ImageFiles.fromBufferedImage(texture), png);
                yield new Path[] {target, png};
            }
        };
    }
}
