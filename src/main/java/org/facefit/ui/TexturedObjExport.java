package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import org.facefit.image.io.ImageFiles;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.io.MeshIO;

/**
 * Writes a textured OBJ: {@code NAME.obj}, {@code NAME.mtl} (its {@code map_Kd} is the texture) and
 * {@code NAME.png}, side by side so any viewer finds them. The OBJ and MTL come from the project's
 * writer ({@link MeshIO#writeObj}); all three writes are atomic.
 */
final class TexturedObjExport {
    private TexturedObjExport() {
    }

    /** Returns the files written: the OBJ, and with a texture and UVs also the MTL and the PNG. */
    static Path[] write(Mesh mesh, BufferedImage texture, Path obj) throws IOException {
        String base = obj.getFileName().toString().replaceFirst("(?i)\\.obj$", "");
        Path dir = obj.toAbsolutePath().getParent();
        Path objFile = dir.resolve(base + ".obj"), mtl = dir.resolve(base + ".mtl"), png = dir.resolve(base + ".png");
        if (texture == null || !mesh.hasTexCoords()) {
            MeshIO.write(mesh, objFile);
            return new Path[] {objFile};
        }
        ImageFiles.writePng(ImageFiles.fromBufferedImage(texture), png);
        MeshIO.writeObj(mesh, objFile, png.getFileName().toString());
        return new Path[] {objFile, mtl, png};
    }
}
