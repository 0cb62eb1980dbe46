package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A photo at the decoder's pixel limit (8192 × 8192 = 2^26 pixels) through {@code map} and
 * {@code scan-import}, each in a child JVM with a 1 GB heap measured by {@code /usr/bin/time}: both
 * succeed (no OutOfMemoryError), the photo is worked on reduced, and the peak resident memory stays
 * within {@link #MAX_RSS_KB}; {@code map --photo} on an 8192² JPEG of the embedded portrait finds the face on the
 * reduced photo.
 */
class BigPhotoCliTest {
    static final int SIDE = 8192;
    /** The bound for any image: 1 GB. */
    static final long MAX_RSS_KB = 1L << 20;
    /** The default project's texture points are on its 512² portrait; they are scaled onto the big photo. */
    static final int PORTRAIT_SIDE = 512;

    @TempDir
    Path dir;
    private Path photo;

    @BeforeEach
    void bigPhoto() throws Exception {
        Assumptions.assumeTrue(Files.isExecutable(Path.of("/usr/bin/time")), "needs /usr/bin/time to measure the child's peak memory");
        photo = new HostileCorpus(dir).png("big.png", SIDE, SIDE);
    }

    /** Runs the command in a child JVM (-Xmx1g); returns the peak RSS in kB after asserting exit 0. */
    private long run(String... args) throws Exception {
        Path stats = dir.resolve("time.txt"), log = dir.resolve("log.txt");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        List<String> cmd = new ArrayList<>(List.of("/usr/bin/time", "-f", "%M %e", "-o", stats.toString(), java, "-Xmx1g",
                "-cp", System.getProperty("java.class.path"), "org.facefit.launch.Launcher"));
        cmd.addAll(List.of(args));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(log.toFile()).start();
        assertTrue(p.waitFor(300, TimeUnit.SECONDS), "ends");
        assertEquals(0, p.exitValue(), Files.readString(log));
        String[] m = Files.readString(stats).strip().split("\\s+");
        long rssKb = Long.parseLong(m[m.length - 2]);
        System.out.printf("%s of %d x %d: peak RSS %d MB, %s s%n", args[0], SIDE, SIDE, rssKb / 1024, m[m.length - 1]);
        assertTrue(rssKb <= MAX_RSS_KB, args[0] + ": peak RSS " + rssKb / 1024 + " MB");
        return rssKb;
    }

    @Test
    void mapWorksOnTheReducedPhotoWithinAGigabyte() throws Exception {
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("texture", photo.toString());
        double s = (double) SIDE / PORTRAIT_SIDE;
        for (JsonNode c : j.get("correspondences")) {
            ArrayNode t = (ArrayNode) c.get("texture");
            double x = t.get(0).asDouble() * s, y = t.get(1).asDouble() * s;
            t.removeAll().add(x).add(y);
        }
        Path project = Files.writeString(dir.resolve("big.facefit.json"), j.toString());
        Path out = dir.resolve("m");
        run("map", "--project", project.toString(), "--no-templates", "--size", "64x64", "--out", out.toString());
        JsonNode metrics = new ObjectMapper().readTree(out.resolve("metrics.json").toFile());
        assertEquals(SIDE + "x" + SIDE, metrics.get("textureSize").get("file").asText());
        assertEquals("2048x2048", metrics.get("textureSize").get("working").asText());
        assertEquals(2048, ImageFiles.read(out.resolve("photo.png")).width);
    }

    @Test
    void scanImportReducesTheTextureWithinAGigabyte() throws Exception {
        Path points = Files.writeString(dir.resolve("points.obj"), "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 0 0 10\n");
        Path out = dir.resolve("scan");
        run("scan-import", "--texture", photo.toString(), "--points", points.toString(), "--out", out.toString());
        assertEquals(4096, ImageFiles.read(out.resolve("texture.png")).width);
    }

    @Test
    void mapPhotoFindsTheFaceOnTheReducedJpegWithinAGigabyte() throws Exception {
        BufferedImage portrait;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            portrait = ImageIO.read(in);
        }
        BufferedImage big = new BufferedImage(SIDE, SIDE, BufferedImage.TYPE_INT_RGB);
        var g = big.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_BILINEAR);
        g.drawImage(portrait, 0, 0, SIDE, SIDE, null);
        g.dispose();
        Path jpeg = dir.resolve("big.jpg");
        assertTrue(ImageIO.write(big, "jpg", jpeg.toFile()), "a JPEG writer");
        big = null;
        Path out = dir.resolve("p");
        run("map", "--photo", jpeg.toString(), "--no-templates", "--size", "64x64", "--out", out.toString());
        JsonNode metrics = new ObjectMapper().readTree(out.resolve("metrics.json").toFile());
        assertEquals("2048x2048", metrics.get("textureSize").get("working").asText());
        assertEquals(0, metrics.get("withoutTemplates").get("wholeHead").get("flippedTriangles").asInt(), "flipped triangles");
    }
}
