package org.facefit.landmarks;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.cli.Main;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * {@code map --photo} (no project: every point suggested, then mapped) on copies of both portraits
 * that the test makes: rotated ±30°, mirrored, cropped, rescaled, and a picture with two faces (the
 * larger one mapped, the other listed on standard output). Each mapping has no flipped triangle and
 * every feature point within {@link #MAX_FEATURE_ERROR_PX} of its texture point. The renders stay in
 * target/map-photo-variants to be looked at.
 */
@Tag("gl")
class MapPhotoVariantsGlTest {
    static final double MAX_FEATURE_ERROR_PX = 0.5;
    static final Path RENDERS = Path.of("target", "map-photo-variants");

    @TempDir
    Path dir;

    @Test
    void variantsMapFoldFree() throws Exception {
        var a = Portraits.astronaut();
        var b = Portraits.biden();
        List<ImageVariants.Variant> variants = List.of(
                ImageVariants.rotated(a, 30),
                ImageVariants.rotated(b, -30),
                ImageVariants.mirrored(b),
                ImageVariants.cropped(b, 250, 100, 640, 640),
                ImageVariants.rescaled(a, 2.5));
        for (ImageVariants.Variant v : variants) map(v.image(), v.name(), false);
        var upper = ImageVariants.cropped(b, 0, 0, 970, 1100).image();
        map(ImageVariants.sideBySide(upper, a, 1.5), "two faces", true);
    }

    private void map(boofcv.struct.image.InterleavedU8 img, String what, boolean twoFaces) throws Exception {
        String name = what.replaceAll("[^A-Za-z0-9.-]", "_");
        Path photo = dir.resolve(name + ".png"), out = RENDERS.resolve(name);
        ImageFiles.writePng(img, photo);
        ByteArrayOutputStream o = new ByteArrayOutputStream(), e = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--photo", photo.toString(), "--out", out.toString(), "--no-templates",
            "--size", "320x320"}, new PrintStream(o, true), new PrintStream(e, true));
        assertEquals(0, code, what + ": " + e);
        JsonNode face = new ObjectMapper().readTree(out.resolve("metrics.json").toFile()).get("withoutTemplates").get("face");
        System.out.printf("%s: %d flipped, feature error max %.4f px%n", what, face.get("flippedTriangles").intValue(),
                face.get("featureErrorMaxPx").doubleValue());
        assertEquals(0, face.get("flippedTriangles").intValue(), what + ": flipped triangles");
        assertTrue(face.get("featureErrorMaxPx").doubleValue() < MAX_FEATURE_ERROR_PX, what + ": " + face);
        assertTrue(Files.size(out.resolve("metrics.json")) > 0);
        if (twoFaces) assertTrue(o.toString().contains("other face(s) listed"), what + ": the other face is listed: " + o);
    }
}
