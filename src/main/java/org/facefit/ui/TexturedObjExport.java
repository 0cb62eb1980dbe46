package org.facefit.ui;

import java.awt.image.BufferedImage;
import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import javax.imageio.ImageIO;
import org.facefit.mesh.Mesh;

/**
 * Writes a textured OBJ: {@code NAME.obj} (v, vt, f v/vt), {@code NAME.mtl} (one material whose
 * {@code map_Kd} is the texture) and {@code NAME.png}, side by side so any viewer finds them.
 */
final class TexturedObjExport {
    private TexturedObjExport() {
    }

    /** Returns the three files written. */
    static Path[] write(Mesh mesh, BufferedImage texture, Path obj) throws IOException {
        String base = obj.getFileName().toString().replaceFirst("(?i)\\.obj$", "");
        Path dir = obj.toAbsolutePath().getParent();
        Path objFile = dir.resolve(base + ".obj"), mtl = dir.resolve(base + ".mtl"), png = dir.resolve(base + ".png");
        boolean textured = texture != null && mesh.hasTexCoords();
        try (BufferedWriter w = Files.newBufferedWriter(objFile, StandardCharsets.UTF_8)) {
            w.write("# written by FaceFit\n");
            if (textured) w.write("mtllib " + mtl.getFileName() + "\n");
            double[] p = mesh.positions();
            for (int i = 0; i < p.length; i += 3) w.write(String.format(Locale.ROOT, "v %.6f %.6f %.6f%n", p[i], p[i + 1], p[i + 2]));
            if (textured) {
                double[] uv = mesh.texCoords();
                for (int i = 0; i < uv.length; i += 2) w.write(String.format(Locale.ROOT, "vt %.6f %.6f%n", uv[i], uv[i + 1]));
                w.write("usemtl facefit_texture\n");
            }
            int[] t = mesh.triangles();
            int[] tt = mesh.triangleTexCoords();
            for (int f = 0; f < t.length; f += 3) {
                w.write('f');
                for (int k = 0; k < 3; k++) {
                    w.write(' ');
                    w.write(Integer.toString(t[f + k] + 1));
                    if (textured) w.write("/" + (tt[f + k] + 1));
                }
                w.write('\n');
            }
        }
        if (!textured) return new Path[] {objFile};
        try (BufferedWriter w = Files.newBufferedWriter(mtl, StandardCharsets.UTF_8)) {
            w.write("# written by FaceFit\nnewmtl facefit_texture\nKa 1 1 1\nKd 1 1 1\nKs 0 0 0\nillum 1\nmap_Kd " + png.getFileName() + "\n");
        }
        if (!ImageIO.write(texture, "png", png.toFile())) throw new IOException(png + ": no PNG writer available");
        return new Path[] {objFile, mtl, png};
    }
}
