package org.facefit.scanner;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Where a point of the scanner frame (mm) appears in a scan's {@code face.png}: the cylindrical rule of
 * {@link CylindricalScan#texture()} (column c shows θ = 2π·((c + steps/2) mod steps)/steps from +z towards
 * +x, row r the height y = yMax − (r + ½)(yMax − yMin)/rows), cut to the face rectangle. Read from the
 * {@code scan.json} that {@link ScanAssembler#writeAll} writes beside {@code face.png}. Pixel centres are at
 * half-integers: the sample of column c is at x = c + ½.
 */
public record FaceTextureRule(int steps, int rows, double yMinMm, double yMaxMm, int faceX, int faceY, int faceWidth, int faceHeight) {

    /** The rule of a scan as assembled. */
    public static FaceTextureRule of(CylindricalScan scan, double halfAngleDeg) {
        int[] f = ScanAssembler.faceRect(scan, halfAngleDeg);
        return new FaceTextureRule(scan.steps(), scan.rows(), scan.yMinMm(), scan.yMaxMm(), f[0], f[1], f[2], f[3]);
    }

    /** Reads {@code dir/scan.json}; an IOException naming the file and the missing field. */
    public static FaceTextureRule read(Path dir) throws IOException {
        Path file = dir.resolve("scan.json");
        if (!Files.exists(file)) throw new IOException(file + ": missing (the scan folder has no assembly description)");
        JsonNode n;
        try {
            n = new ObjectMapper().readTree(file.toFile());
        } catch (IOException e) {
            throw new IOException(file + ": not JSON: " + e.getMessage(), e);
        }
        JsonNode f = n.path("faceRect");
        String[] need = {"steps", "rows", "yMinMm", "yMaxMm"};
        for (String k : need) if (!n.path(k).isNumber()) throw new IOException(file + ": no number \"" + k + "\"");
        for (String k : new String[] {"x", "y", "width", "height"}) {
            if (!f.path(k).isNumber()) throw new IOException(file + ": no number \"faceRect." + k + "\"");
        }
        FaceTextureRule r = new FaceTextureRule(n.get("steps").asInt(), n.get("rows").asInt(), n.get("yMinMm").asDouble(),
                n.get("yMaxMm").asDouble(), f.get("x").asInt(), f.get("y").asInt(), f.get("width").asInt(), f.get("height").asInt());
        if (r.steps <= 0 || r.rows <= 0 || !(r.yMaxMm > r.yMinMm)) throw new IOException(file + ": sizes or vertical extent not valid");
        return r;
    }

    /** {x, y} in face.png pixels of the scanner-frame point (x, y, z) in mm. */
    public double[] facePixel(double xMm, double yMm, double zMm) {
        double theta = Math.atan2(xMm, zMm);
        double column = steps / 2.0 + theta * steps / (2 * Math.PI) + 0.5;
        double row = (yMaxMm - yMm) * rows / (yMaxMm - yMinMm);
        return new double[] {column - faceX, row - faceY};
    }

    /** Whether a face.png position lies on the image. */
    public boolean insideFace(double[] px) {
        return px[0] >= 0 && px[0] <= faceWidth && px[1] >= 0 && px[1] <= faceHeight;
    }
}
