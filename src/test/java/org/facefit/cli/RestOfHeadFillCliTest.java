package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintStream;
import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.mapping.MappingSession;
import org.facefit.mesh.Mesh;
import org.facefit.project.MappingOptions;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/** ./facefit map --fill-outside auto|off. */
class RestOfHeadFillCliTest {
    @Test
    void flagOverridesTheProjectAndBadValuesAreOneLine() throws CliException {
        MappingOptions d = MappingOptions.defaults();
        Args a = new Args("map").option("fill-outside").parse(List.of("--fill-outside", "off"));
        assertEquals("off", MapCommand.mappingOptions(d, a).fillOutside());
        assertEquals("auto", MapCommand.mappingOptions(d, new Args("map").option("fill-outside").parse(List.of())).fillOutside());
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", "/tmp/x", "--fill-outside", "maybe"}, new PrintStream(new ByteArrayOutputStream()), new PrintStream(err));
        assertTrue(code != 0);
        assertEquals(1, err.toString().strip().lines().count(), err.toString());
        assertTrue(err.toString().contains("--fill-outside") && err.toString().contains("maybe"), err.toString());
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        Main.run(new String[] {"map", "--help"}, new PrintStream(out), new PrintStream(new ByteArrayOutputStream()));
        assertTrue(out.toString().contains("--fill-outside auto|off"), out.toString());
    }

    @Test
    void offIsTheIdentityAndAutoIsRecorded() throws Exception {
        InterleavedU8 photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        int[] before = Rgba.toArgb(photo).clone();
        Mesh mesh = EmbeddedData.genericHead();
        Project p = Project.defaultProject();
        p.setMapping(p.mapping().withFillOutside("off"));
        MappingSession s = new MappingSession(p, mesh, photo.width, photo.height);
        s.solve();
        ObjectNode m = new ObjectMapper().createObjectNode();
        assertSame(photo, MapOutputs.renderingTexture(s, mesh, photo, m), "off: the photo itself");
        assertEquals(0, m.get("filledPixels").asInt());
        p.setMapping(p.mapping().withFillOutside("auto"));
        ObjectNode m2 = new ObjectMapper().createObjectNode();
        InterleavedU8 filled = MapOutputs.renderingTexture(s, mesh, photo, m2);
        assertTrue(m2.get("filledPixels").asInt() > 0, m2.toString());
        assertTrue(m2.has("ms") && m2.has("cutY") && m2.has("skin"), m2.toString());
        assertTrue(!java.util.Arrays.equals(before, Rgba.toArgb(filled)));
        assertTrue(java.util.Arrays.equals(before, Rgba.toArgb(photo)), "the photo is never changed");
        ObjectNode opts = new ObjectMapper().createObjectNode();
        MapMetrics.putMappingOptions(opts, s);
        assertEquals("auto", opts.get("mapping").get("fillOutside").asText());
    }
}
