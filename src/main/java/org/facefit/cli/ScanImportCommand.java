package org.facefit.cli;

import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.scanner.PointCloudFiles;
import org.facefit.scanner.ScanImport;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;

/** {@code ./facefit scan-import}: bring in a scan saved as files by a scanner's own software. */
public final class ScanImportCommand implements Command {
    @Override
    public String name() {
        return "scan-import";
    }

    @Override
    public String summary() {
        return "import a scan exported as files (360-degree texture + PLY/OBJ point cloud)";
    }

    @Override
    public String usage() {
        return """
                Usage: ./facefit scan-import --texture T.png|T.jpg --points P.ply|P.obj --out DIR [options]
                Writes DIR/texture.png, face.png, points.ply and scan.json, ready for './facefit fit-scan --scan DIR'.
                  --texture FILE     the cylindrical 360-degree texture (PNG or JPEG)
                  --points FILE      the point cloud (PLY ascii/binary, or the v lines of an OBJ)
                  --out DIR          the scan folder to write
                  --unit-mm U        mm per point unit (default 1; 10 for cm, 1000 for m)
                  --face-x F         the face centre's column as a fraction of the texture width (default 0.5)
                The point cloud must have +y up and +z out of the face, like FaceFit's heads. A texture
                larger than 4096 pixels a side is reduced by a power of two (box averages) to fit.
                """;
    }

    @Override
    public int run(List<String> argList, PrintStream out, PrintStream err) throws CliException {
        Args a = new Args(name()).option("texture").option("points").option("out").option("unit-mm").option("face-x").parse(argList);
        Path tex = Path.of(a.require("texture")), pts = Path.of(a.require("points")), dir = Path.of(a.require("out"));
        double unit = a.doubleValue("unit-mm", 1), faceX = a.doubleValue("face-x", 0.5);
        if (!(unit > 0)) throw new CliException("--unit-mm must be positive");
        if (!(faceX >= 0 && faceX <= 1)) throw new CliException("--face-x must be in [0, 1], got " + faceX);
        try {
            ImageFiles.Fitted fitted = ImageFiles.readToFit(tex, ScanImport.MAX_TEXTURE_SIDE);
            InterleavedU8 image = fitted.image();
            double[] points = PointCloudFiles.read(pts);
            ScanImport.write(image, points, unit, faceX, dir);
            String reduced = fitted.reduced() ? " (reduced from " + fitted.fileWidth() + "x" + fitted.fileHeight() + ")" : "";
            out.println("scan-import: " + points.length / 3 + " points and a " + image.width + "x" + image.height + " texture" + reduced
                    + " into " + dir);
            return 0;
        } catch (IOException e) {
            throw new CliException(e.getMessage(), 1);
        }
    }
}
