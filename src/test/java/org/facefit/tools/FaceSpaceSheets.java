package org.facefit.tools;

import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import org.facefit.facespace.FaceSpace;
import org.facefit.facespace.PcaBuilder;
import org.facefit.facespace.PcaSpace;
import org.facefit.facespace.PopulationSampler;
import org.facefit.facespace.ReferenceModel;
import org.facefit.facespace.TargetLibrary;
import org.facefit.mesh.Mesh;

/**
 * Draws the check images of docs/facespace.md: a contact sheet of the first 24 faces of the built-in
 * population (front and side), and the mean face with ±3σ of the first four global modes.
 */
public final class FaceSpaceSheets {
    static final int CELL = 300;

    public static void main(String[] args) throws Exception {
        ReferenceModel ref = ReferenceModel.embedded();
        List<double[]> faces = new PopulationSampler(TargetLibrary.embedded(), ref.mesh().positions())
                .sampleAligned(PopulationSampler.Config.defaults(), ref);
        Path out = Path.of("docs/images");
        Files.createDirectories(out);
        BufferedImage sheet = new BufferedImage(8 * CELL, 6 * CELL, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = sheet.createGraphics();
        for (int i = 0; i < 24; i++) {
            int col = i % 4, row = i / 4;
            g.drawImage(view(ref.mesh(), faces.get(i), HeadViews.View.FRONT, "#" + i), 2 * col * CELL, row * CELL, null);
            g.drawImage(view(ref.mesh(), faces.get(i), HeadViews.View.SIDE_RIGHT, ""), (2 * col + 1) * CELL, row * CELL, null);
        }
        g.dispose();
        ImageIO.write(sheet, "png", out.resolve("facespace-population.png").toFile());
        FaceSpace fs = FaceSpace.build(faces, ref, PcaBuilder.DEFAULT_KEEP);
        PcaSpace gl = fs.global();
        BufferedImage modes = new BufferedImage(6 * CELL, 4 * CELL, BufferedImage.TYPE_INT_RGB);
        g = modes.createGraphics();
        for (int m = 0; m < 4; m++) {
            for (int s = 0; s < 3; s++) {
                double[] c = new double[m + 1];
                c[m] = (s - 1) * 3 * Math.sqrt(gl.variance(m));
                double[] p = new double[3 * fs.vertexCount()];
                gl.scatter(gl.reconstruct(c), p);
                String label = "mode " + (m + 1) + (s == 0 ? " -3σ" : s == 1 ? " mean" : " +3σ");
                g.drawImage(view(ref.mesh(), p, HeadViews.View.FRONT, label), 2 * s * CELL, m * CELL, null);
                g.drawImage(view(ref.mesh(), p, HeadViews.View.SIDE_RIGHT, ""), (2 * s + 1) * CELL, m * CELL, null);
            }
        }
        g.dispose();
        ImageIO.write(modes, "png", out.resolve("facespace-modes.png").toFile());
    }

    static BufferedImage view(Mesh reference, double[] positions, HeadViews.View view, String label) {
        Mesh m = reference.copy();
        System.arraycopy(positions, 0, m.positions(), 0, positions.length);
        HeadViews hv = new HeadViews(m, view, CELL, CELL, view == HeadViews.View.FRONT ? 0 : 0.35, 7.1, 1.4);
        Graphics2D g = hv.image().createGraphics();
        g.setColor(Color.DARK_GRAY);
        g.drawString(label, 6, 16);
        g.dispose();
        return hv.image();
    }
}
