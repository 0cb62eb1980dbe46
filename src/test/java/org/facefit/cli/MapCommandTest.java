package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.util.Map;
import org.junit.jupiter.api.Test;

class MapCommandTest {
    @Test
    void parsesTemplateOverrides() throws CliException {
        Map<String, Map<String, Double>> o = MapCommand.overrides("mouth.L=0.3, left-eye.w_upper=-0.07");
        assertEquals(0.3, o.get("mouth").get("L"));
        assertEquals(-0.07, o.get("left-eye").get("w_upper"));
        assertTrue(MapCommand.overrides("").isEmpty());
    }

    @Test
    void badTemplateOverrideIsOneLine() {
        CliException e = assertThrows(CliException.class, () -> MapCommand.overrides("mouth.L=abc"));
        assertTrue(e.getMessage().contains("'abc' is not a number"), e.getMessage());
        assertThrows(CliException.class, () -> MapCommand.overrides("mouthL=1"));
    }

    @Test
    void helpListsEveryOption() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertEquals(0, Main.run(new String[] {"map", "--help"}, new PrintStream(out), new PrintStream(new ByteArrayOutputStream())));
        for (String opt : new String[] {"--out", "--project", "--size", "--no-templates", "--direct", "--template", "--parameterization", "--interpolate-contours"}) assertTrue(out.toString().contains(opt), opt);
        for (String kind : org.facefit.project.MappingOptions.PARAMETERIZATIONS) assertTrue(out.toString().contains(kind), kind);
        assertTrue(out.toString().contains("interior point constraints"));
    }

    @Test
    void mappingOptionOverridesAndTheirErrors() throws CliException {
        org.facefit.project.MappingOptions d = org.facefit.project.MappingOptions.defaults();
        org.facefit.project.MappingOptions o = MapCommand.mappingOptions(d, new Args("map").option("parameterization").option("interpolate-contours")
                .parse(java.util.List.of("--parameterization", "uniform", "--interpolate-contours", "false")));
        assertEquals("uniform", o.parameterization());
        assertEquals(false, o.interpolateContours());
        assertEquals(d, MapCommand.mappingOptions(d, new Args("map").option("parameterization").option("interpolate-contours").parse(java.util.List.of())));
        for (String[] bad : new String[][] {{"map", "--out", "/tmp/x", "--parameterization", "harmonic"}, {"map", "--out", "/tmp/x", "--interpolate-contours", "yes"}}) {
            ByteArrayOutputStream err = new ByteArrayOutputStream();
            int code = Main.run(bad, new PrintStream(new ByteArrayOutputStream()), new PrintStream(err));
            assertTrue(code != 0);
            assertEquals(1, err.toString().strip().lines().count(), err.toString());
            assertTrue(err.toString().contains(bad[3]), err.toString());
        }
    }

    @Test
    void metricsRecordTheOptionsAndTheConstraints() {
        org.facefit.project.Project p = org.facefit.project.Project.defaultProject();
        p.setMapping(new org.facefit.project.MappingOptions("shape-preserving", p.mapping().region(), false));
        int nose = p.correspondences().add(org.facefit.correspond.SurfacePoint.ofVertex(org.facefit.correspond.HeadLandmarks.embedded().vertex("prn")),
                new org.facefit.correspond.TexturePoint(256, 250), "prn").id();
        org.facefit.mapping.MappingSession s = new org.facefit.mapping.MappingSession(p, org.facefit.data.EmbeddedData.genericHead(), 512, 512);
        s.solve();
        com.fasterxml.jackson.databind.node.ObjectNode m = new com.fasterxml.jackson.databind.ObjectMapper().createObjectNode();
        MapMetrics.putMappingOptions(m, s);
        assertEquals("shape-preserving", m.get("mapping").get("parameterization").asText());
        assertEquals(false, m.get("mapping").get("interpolateContours").asBoolean());
        // the lips' outline points and the nose tip: all inside the face, on no contour bounding it
        int outline = p.contour(org.facefit.correspond.FeatureContour.Name.MOUTH_OUTER).orElseThrow().size();
        assertEquals(outline + 1, m.get("interiorConstraints").asInt());
        assertEquals(nose, m.get("interiorConstraintIds").get(outline).asInt());
        assertEquals(0, m.get("ignoredCorrespondences").asInt());
    }

    @Test
    void missingProjectFileIsOneLine() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", "/tmp/x", "--project", "/nonexistent/p.json"}, new PrintStream(new ByteArrayOutputStream()), new PrintStream(err));
        assertTrue(code != 0);
        assertEquals(1, err.toString().strip().lines().count(), err.toString());
    }
}
