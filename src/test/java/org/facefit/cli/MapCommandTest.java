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
        for (String opt : new String[] {"--out", "--project", "--size", "--no-templates", "--direct", "--template"}) assertTrue(out.toString().contains(opt), opt);
    }

    @Test
    void missingProjectFileIsOneLine() {
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(new String[] {"map", "--out", "/tmp/x", "--project", "/nonexistent/p.json"}, new PrintStream(new ByteArrayOutputStream()), new PrintStream(err));
        assertTrue(code != 0);
        assertEquals(1, err.toString().strip().lines().count(), err.toString());
    }
}
