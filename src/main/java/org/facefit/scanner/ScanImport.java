package org.facefit.scanner;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * Imports a scan that a scanner exported as files — a cylindrical 360° texture and a point cloud
 * (PLY or OBJ) — into the folder layout of {@link ScanAssembler}: texture.png, face.png, points.ply,
 * scan.json. The texture is assumed to span 360° with the face at column {@code faceCentreX}
 * (a fraction of the width; 0.5 = middle, as FaceFit writes its own).
 */
public final class ScanImport {
    /**
     * The largest texture side imported: 4096 pixels (a 360° texture of 4096 columns has 11 per
     * degree; 64 MiB as RGBA). Larger files are reduced to fit while they are decoded.
     */
    public static final int MAX_TEXTURE_SIDE = 4096;

    private ScanImport() {
    }

    /**
     * @param texture     the decoded 360° texture
     * @param points      #P × 3 points in the file's units
     * @param unitMm      mm per point unit (1 for mm, 10 for cm, 1000 for m)
     * @param faceCentreX column of the face centre as a fraction of the width
     */
    public static void write(InterleavedU8 texture, double[] points, double unitMm, double faceCentreX, Path dir) throws IOException {
        if (!(faceCentreX >= 0 && faceCentreX <= 1)) throw new IllegalArgumentException(
                "face centre must be in [0, 1], got " + faceCentreX);
        Files.createDirectories(dir);
        int w = texture.width, h = texture.height;
        // Roll the image so that the face is in the middle, as in FaceFit's own texture.png.
        int shift = (int) Math.round((0.5 - faceCentreX) * w);
        InterleavedU8 rolled = Rgba.create(w, h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) Rgba.set(rolled, Math.floorMod(x + shift, w), y, Rgba.get(texture, x, y));
        ImageFiles.writePng(rolled, dir.resolve("texture.png"));
        int half = (int) Math.round(ScanAssembler.FACE_HALF_ANGLE_DEG / 360.0 * w);
        int x0 = Math.max(0, w / 2 - half), x1 = Math.min(w, w / 2 + half + 1);
        InterleavedU8 face = Rgba.create(x1 - x0, h);
        for (int y = 0; y < h; y++) for (int x = x0; x < x1; x++) Rgba.set(face, x - x0, y, Rgba.get(rolled, x, y));
        ImageFiles.writePng(face, dir.resolve("face.png"));
        double[] mm = points.clone();
        for (int i = 0; i < mm.length; i++) mm[i] *= unitMm;
        PointCloudFiles.writePly(mm, null, dir.resolve("points.ply"));
        ObjectMapper json = new ObjectMapper();
        ObjectNode n = json.createObjectNode();
        n.put("format", "facefit-scan-assembly").put("version", 1).put("imported", true).put("textureWidth", w)
                .put("textureHeight", h).put("points", mm.length / 3).put("unitMmOfSource", unitMm).put("faceCentreXOfSource", faceCentreX);
        n.putObject("faceRect").put("x", x0).put("y", 0).put("width", x1 - x0).put("height", h)
                .put("halfAngleDeg", ScanAssembler.FACE_HALF_ANGLE_DEG);
        ScanStore.writeAtomically(dir.resolve("scan.json"), json.writerWithDefaultPrettyPrinter().writeValueAsBytes(n));
    }
}
