package org.facefit.scanner;

import org.facefit.files.AtomicFiles;
import org.facefit.files.InputFiles;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;

import java.io.BufferedOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Turns a stored scan into files for the mapping (FaceFit paper §3: the 360° texture and the range
 * data that scales the generic head):
 * <pre>
 *   texture.png    360° cylindrical texture, #steps × #rows, face in the middle (θ = −180°…180°)
 *   face.png       the "texture of interest": the face region cut from texture.png
 *   range.pfm      cylindrical range map, radius in mm as 32-bit floats (PFM; NaN = no data), same layout as texture.png
 *   points.ply     the valid samples as a coloured point cloud (binary little-endian PLY, mm, scanner frame)
 *   scan.json      sizes, vertical extent, the column ↔ θ rule and the face crop rectangle
 * </pre>
 */
public final class ScanAssembler {
    /** Default half-width of the face region around θ = 0 (the paper's texture of interest). */
    public static final double FACE_HALF_ANGLE_DEG = 75;

    private ScanAssembler() {
    }

    /** Reads every complete step of a store into a cylindrical map (missing steps stay invalid). */
    public static CylindricalScan assemble(ScanStore store) throws IOException {
        CylindricalScan scan = new CylindricalScan(store.steps(), store.rows(), store.yMinMm(), store.yMaxMm());
        for (int s = 0; s < store.steps(); s++) {
            if (store.hasRange(s)) scan.put(store.range(s));
            if (store.hasTexture(s)) scan.put(store.texture(s));
        }
        return scan;
    }

    /** The face rectangle of {@link CylindricalScan#texture()}: x, y, width, height in pixels. */
    public static int[] faceRect(CylindricalScan scan, double halfAngleDeg) {
        int half = (int) Math.round(halfAngleDeg / 360.0 * scan.steps());
        int mid = scan.steps() / 2; // column showing step 0 (θ = 0)
        int x0 = Math.max(0, mid - half), x1 = Math.min(scan.steps(), mid + half + 1);
        // Rows: from the top of the valid data around the face down to its lowest valid row.
        int top = scan.rows(), bottom = -1;
        for (int r = 0; r < scan.rows(); r++) {
            for (int c = x0; c < x1; c++) {
                if (scan.valid(scan.stepOfColumn(c), r)) {
                    top = Math.min(top, r);
                    bottom = Math.max(bottom, r);
                }
            }
        }
        if (bottom < 0) {
            top = 0;
            bottom = scan.rows() - 1;
        }
        return new int[] {x0, top, x1 - x0, bottom - top + 1};
    }

    /** The face region of the 360° texture. */
    public static InterleavedU8 faceTexture(CylindricalScan scan, double halfAngleDeg) {
        InterleavedU8 all = scan.texture();
        int[] r = faceRect(scan, halfAngleDeg);
        InterleavedU8 out = Rgba.create(r[2], r[3]);
        for (int y = 0; y < r[3]; y++) for (int x = 0; x < r[2]; x++) Rgba.set(out, x, y, Rgba.get(all, r[0] + x, r[1] + y));
        return out;
    }

    /**
     * The files {@link #writeAll} writes, points.ply first: the file {@code fit-scan} reads, removed
     * first by {@link #removeOutputs} so that a removal cut short never leaves it beside a newer scan.
     */
    public static final List<String> OUTPUTS = List.of("points.ply", "texture.png", "face.png", "range.pfm",
            "scan.json");

    /** The assembled files present in {@code dir}. */
    public static List<String> outputsIn(Path dir) {
        return OUTPUTS.stream().filter(n -> Files.exists(dir.resolve(n))).toList();
    }

    /** Deletes the assembled files in {@code dir}, in the order of {@link #OUTPUTS}. */
    public static void removeOutputs(Path dir) throws IOException {
        for (String n : OUTPUTS) Files.deleteIfExists(dir.resolve(n));
    }

    /** Writes texture.png, face.png, range.pfm, points.ply and scan.json into {@code dir}. */
    public static void writeAll(CylindricalScan scan, Path dir) throws IOException {
        Files.createDirectories(dir);
        ImageFiles.writePng(scan.texture(), dir.resolve("texture.png"));
        ImageFiles.writePng(faceTexture(scan, FACE_HALF_ANGLE_DEG), dir.resolve("face.png"));
        writePfm(scan, dir.resolve("range.pfm"));
        int[] colors = new int[scan.validCount()];
        double[] pts = scan.points(colors);
        PointCloudFiles.writePly(pts, colors, dir.resolve("points.ply"));
        int[] face = faceRect(scan, FACE_HALF_ANGLE_DEG);
        ObjectMapper json = new ObjectMapper();
        ObjectNode n = json.createObjectNode();
        n.put("format", "facefit-scan-assembly").put("version", 1).put("steps", scan.steps()).put("rows", scan.rows())
                .put("yMinMm", scan.yMinMm()).put("yMaxMm", scan.yMaxMm()).put("validSamples", scan.validCount())
                .put("columnRule", "column c shows step (c + steps/2) mod steps; step s is at theta = 360*s/steps deg from +z towards +x")
                .put("rowRule", "row r is at y = yMaxMm - (r + 0.5) * (yMaxMm - yMinMm) / rows");
        ObjectNode f = n.putObject("faceRect");
        f.put("x", face[0]).put("y", face[1]).put("width", face[2]).put("height", face[3]).put("halfAngleDeg", FACE_HALF_ANGLE_DEG);
        ScanStore.writeAtomically(dir.resolve("scan.json"), json.writerWithDefaultPrettyPrinter().writeValueAsBytes(n));
    }

    /**
     * Writes the range map as a Portable Float Map ("Pf", one channel, little-endian, rows bottom to
     * top as PFM requires), in the column order of {@link CylindricalScan#texture()}.
     */
    public static void writePfm(CylindricalScan scan, Path file) throws IOException {
        AtomicFiles.write(file, out -> {
            out.write(("Pf\n" + scan.steps() + " " + scan.rows() + "\n-1.0\n").getBytes(StandardCharsets.US_ASCII));
            ByteBuffer b = ByteBuffer.allocate(4 * scan.steps()).order(ByteOrder.LITTLE_ENDIAN);
            for (int r = scan.rows() - 1; r >= 0; r--) {
                b.clear();
                for (int c = 0; c < scan.steps(); c++) b.putFloat((float) scan.radius(scan.stepOfColumn(c), r));
                out.write(b.array());
            }
        });
    }

    /** Reads a range map written by {@link #writePfm} back (radius per texture pixel, row 0 on top). */
    public static float[] readPfm(Path file, int[] sizeOut) throws IOException {
        byte[] all = InputFiles.readAllBytes(file);
        int pos = 0;
        String[] tok = new String[3];
        for (int t = 0; t < 3; t++) {
            while (pos < all.length && Character.isWhitespace(all[pos])) pos++;
            int s = pos;
            while (pos < all.length && !Character.isWhitespace(all[pos])) pos++;
            if (t == 1) {
                tok[1] = new String(all, s, pos - s);
                while (pos < all.length && Character.isWhitespace(all[pos]) && all[pos] != '\n') pos++;
                s = pos;
                while (pos < all.length && !Character.isWhitespace(all[pos])) pos++;
                tok[1] += " " + new String(all, s, pos - s);
            } else {
                tok[t] = new String(all, s, pos - s);
            }
        }
        pos++; // the single whitespace after the scale
        if (!"Pf".equals(tok[0])) throw new IOException(file + ": byte 0: not a one-channel PFM (\"Pf\")");
        String[] wh = tok[1].trim().split("\\s+");
        int w, h;
        double scale;
        try {
            w = Integer.parseInt(wh[0]);
            h = Integer.parseInt(wh[1]);
            scale = Double.parseDouble(tok[2]);
        } catch (RuntimeException e) {
            throw new IOException(file + ": bad PFM header '" + tok[1] + " " + tok[2] + "'");
        }
        if ((long) w * h * 4 != all.length - pos) {
            throw new IOException(file + ": byte " + pos + ": PFM of " + w + "x" + h + " needs " + (4L * w * h) + " data bytes, file has "
                    + (all.length - pos));
        }
        ByteBuffer b = ByteBuffer.wrap(all, pos, all.length - pos).order(scale < 0 ? ByteOrder.LITTLE_ENDIAN : ByteOrder.BIG_ENDIAN);
        float[] out = new float[w * h];
        for (int r = h - 1; r >= 0; r--) for (int c = 0; c < w; c++) out[r * w + c] = b.getFloat();
        sizeOut[0] = w;
        sizeOut[1] = h;
        return out;
    }

}
