package org.facefit.scanner;

import org.facefit.files.InputFiles;
import com.fasterxml.jackson.core.JsonProcessingException;
import org.facefit.files.AtomicFiles;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.BitSet;
import java.util.stream.IntStream;

/**
 * A scan on disk, written as it arrives so that a partial scan is never lost (docs/scanner.md).
 * Layout of the folder:
 * <pre>
 *   manifest.json          format, steps, rows, vertical extent, scanner model/firmware, status
 *   steps/range_SSSS.bin   the RANGE_PROFILE payload of step SSSS, exactly as received
 *   steps/tex_SSSS.bin     the TEXTURE_STRIP payload of step SSSS
 * </pre>
 * Every file is written atomically: to a temporary name, forced to the disk ({@code fsync}), then
 * renamed. A step is complete when both its files exist; which steps are complete is read from the
 * folder itself, so a crash between files costs at most the one step. {@link #missingSteps()} is what a
 * resume asks the scanner for; {@link #discard()} deletes the scan.
 */
public final class ScanStore {
    public static final String FORMAT = "facefit-scan";
    public static final int VERSION = 1;
    private static final ObjectMapper JSON = new ObjectMapper();

    /** Status recorded in the manifest. */
    public enum Status { PARTIAL, COMPLETE }

    private final Path dir;
    private final int steps;
    private final int rows;
    private final double yMinMm;
    private final double yMaxMm;
    private final String model;
    private final String firmware;
    private final BitSet haveRange = new BitSet();
    private final BitSet haveTexture = new BitSet();

    private ScanStore(Path dir, int steps, int rows, double yMinMm, double yMaxMm, String model, String firmware) {
        this.dir = dir;
        this.steps = steps;
        this.rows = rows;
        this.yMinMm = yMinMm;
        this.yMaxMm = yMaxMm;
        this.model = model;
        this.firmware = firmware;
    }

    /** True if {@code dir} holds a scan manifest. */
    public static boolean exists(Path dir) {
        return Files.isRegularFile(dir.resolve("manifest.json"));
    }

    /**
     * Starts a new scan in {@code dir} (created if missing). Refuses a folder that already holds a scan
     * so that nothing is overwritten by accident: {@link #open} it to resume, or {@link #discard()} it.
     */
    public static ScanStore create(Path dir, int steps, int rows, Messages.Ident ident) throws IOException {
        if (exists(dir)) throw new IOException(dir + " already holds a scan (resume it or discard it)");
        Files.createDirectories(dir.resolve("steps"));
        ScanStore s = new ScanStore(dir, steps, rows, ident.yMinMm(), ident.yMaxMm(), ident.model(), ident.firmware());
        s.writeManifest(Status.PARTIAL);
        return s;
    }

    /** Opens an existing scan folder, partial or complete. */
    public static ScanStore open(Path dir) throws IOException {
        Path mf = dir.resolve("manifest.json");
        if (!Files.isRegularFile(mf)) throw new IOException(dir + ": no scan here (manifest.json missing)");
        JsonNode n;
        try {
            n = JSON.readTree(mf.toFile());
        } catch (JsonProcessingException e) {
            throw new IOException(mf + ": not valid JSON at line " + e.getLocation().getLineNr() + ": " + e.getOriginalMessage());
        }
        if (!FORMAT.equals(n.path("format").asText())) throw new IOException(mf + ": \"format\" is not \"" + FORMAT + "\"");
        int steps = n.path("steps").asInt(-1), rows = n.path("rows").asInt(-1);
        if (steps < 1 || rows < 1) throw new IOException(mf + ": \"steps\" and \"rows\" must be positive whole numbers");
        ScanStore s = new ScanStore(dir, steps, rows, n.path("yMinMm").asDouble(), n.path("yMaxMm").asDouble(),
                n.path("model").asText(""), n.path("firmware").asText(""));
        Path sd = dir.resolve("steps");
        if (Files.isDirectory(sd)) {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(sd, "*.bin")) {
                for (Path p : ds) {
                    String f = p.getFileName().toString();
                    int step = parseStep(f);
                    if (step < 0 || step >= steps) continue;
                    if (f.startsWith("range_")) s.haveRange.set(step);
                    else if (f.startsWith("tex_")) s.haveTexture.set(step);
                }
            }
        }
        return s;
    }

    private static int parseStep(String f) {
        int u = f.indexOf('_'), d = f.lastIndexOf(".bin");
        if (u < 0 || d <= u) return -1;
        try {
            return Integer.parseInt(f.substring(u + 1, d));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /** Stores the range profile of its step (atomically, fsynced). */
    public synchronized void putRange(Messages.RangeProfile r) throws IOException {
        check(r.step(), r.rows());
        writeAtomically(rangeFile(r.step()), r.encode());
        haveRange.set(r.step());
    }

    /** Stores the texture strip of its step (atomically, fsynced). */
    public synchronized void putTexture(Messages.TextureStrip t) throws IOException {
        check(t.step(), t.rows());
        writeAtomically(textureFile(t.step()), t.encode());
        haveTexture.set(t.step());
    }

    private void check(int step, int r) throws IOException {
        if (step >= steps) throw new IOException("step " + step + " outside this scan of " + steps + " steps");
        if (r != rows) throw new IOException("step " + step + " has " + r + " rows, this scan has " + rows);
    }

    /** Reads back the range profile of a stored step. */
    public Messages.RangeProfile range(int step) throws IOException {
        try {
            return Messages.RangeProfile.decode(InputFiles.readAllBytes(rangeFile(step)));
        } catch (ProtocolException e) {
            throw new IOException(rangeFile(step) + ": " + e.getMessage());
        }
    }

    /** Reads back the texture strip of a stored step. */
    public Messages.TextureStrip texture(int step) throws IOException {
        try {
            return Messages.TextureStrip.decode(InputFiles.readAllBytes(textureFile(step)));
        } catch (ProtocolException e) {
            throw new IOException(textureFile(step) + ": " + e.getMessage());
        }
    }

    public synchronized boolean isComplete(int step) {
        return haveRange.get(step) && haveTexture.get(step);
    }

    public synchronized boolean hasRange(int step) {
        return haveRange.get(step);
    }

    public synchronized boolean hasTexture(int step) {
        return haveTexture.get(step);
    }

    /** Steps missing a range profile or a texture strip, ascending. */
    public synchronized int[] missingSteps() {
        return IntStream.range(0, steps).filter(s -> !isComplete(s)).toArray();
    }

    public synchronized int completeCount() {
        int n = 0;
        for (int s = 0; s < steps; s++) if (isComplete(s)) n++;
        return n;
    }

    /** Records the status in the manifest (COMPLETE only when no step is missing). */
    public synchronized void markStatus(Status status) throws IOException {
        if (status == Status.COMPLETE && missingSteps().length > 0) {
            throw new IOException("scan in " + dir + " still misses " + missingSteps().length + " step(s)");
        }
        writeManifest(status);
    }

    /** The status in the manifest on disk. */
    public Status status() throws IOException {
        JsonNode n = JSON.readTree(dir.resolve("manifest.json").toFile());
        return "complete".equals(n.path("status").asText()) ? Status.COMPLETE : Status.PARTIAL;
    }

    /**
     * Deletes the whole scan: the files assembled from it (points.ply first), its step files, then its
     * manifest; the folder too if it is then empty. A discard cut short leaves a store that is still
     * whole, or no store and no points.ply.
     */
    public static void discard(Path dir) throws IOException {
        if (Files.isDirectory(dir)) ScanAssembler.removeOutputs(dir);
        Path sd = dir.resolve("steps");
        if (Files.isDirectory(sd)) {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(sd)) {
                for (Path p : ds) Files.delete(p);
            }
            Files.delete(sd);
        }
        Files.deleteIfExists(dir.resolve("manifest.json"));
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir)) {
            if (!ds.iterator().hasNext()) Files.delete(dir);
        }
    }

    /** Deletes this scan; see {@link #discard(Path)}. */
    public void discard() throws IOException {
        discard(dir);
    }

    private void writeManifest(Status status) throws IOException {
        ObjectNode n = JSON.createObjectNode();
        n.put("format", FORMAT).put("version", VERSION).put("steps", steps).put("rows", rows)
                .put("yMinMm", yMinMm).put("yMaxMm", yMaxMm).put("model", model).put("firmware", firmware)
                .put("radiusUnitMm", Messages.RADIUS_UNIT_MM)
                .put("status", status == Status.COMPLETE ? "complete" : "partial")
                .put("note", "step s is at theta = 360*s/steps degrees from +z (the face) towards +x; row 0 is the top (yMaxMm)");
        writeAtomically(dir.resolve("manifest.json"), JSON.writerWithDefaultPrettyPrinter().writeValueAsBytes(n));
    }

    /** Write to a temporary file, fsync, rename over the target (atomic where the file system allows). */
    static void writeAtomically(Path target, byte[] data) throws IOException {
        AtomicFiles.write(target, data, true);
    }

    private Path rangeFile(int step) {
        return dir.resolve("steps").resolve(String.format("range_%04d.bin", step));
    }

    private Path textureFile(int step) {
        return dir.resolve("steps").resolve(String.format("tex_%04d.bin", step));
    }

    public Path dir() { return dir; }
    public int steps() { return steps; }
    public int rows() { return rows; }
    public double yMinMm() { return yMinMm; }
    public double yMaxMm() { return yMaxMm; }
    public String model() { return model; }
    public String firmware() { return firmware; }
}
