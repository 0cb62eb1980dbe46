package org.facefit.launch;

import static org.junit.jupiter.api.Assertions.*;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import org.facefit.cli.CliException;
import org.facefit.cli.Command;
import org.facefit.teach.Stage;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The {@code teach} command as the launcher composes it: cli's command with the stepper's painter. */
class TeachCommandTest {
    private static Command teach() {
        return Launcher.commands().stream().filter(c -> c.name().equals("teach")).findFirst().orElseThrow();
    }

    @Test
    void exportsAllStages(@TempDir Path dir) throws Exception {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int code = teach().run(List.of("--out", dir.resolve("t").toString()), new PrintStream(out), System.err);
        assertEquals(0, code);
        for (Stage s : Stage.values()) {
            assertTrue(Files.size(dir.resolve("t").resolve(s.fileStem() + ".png")) > 0);
            assertTrue(Files.size(dir.resolve("t").resolve(s.fileStem() + ".csv")) > 0);
        }
        assertEquals(Stage.values().length, out.toString().lines().count());
    }

    @Test
    void helpListsTheComposedCommand() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        assertEquals(0, Launcher.run(new String[] {"--help"}, new PrintStream(out), System.err));
        assertTrue(out.toString().contains("teach "), out.toString());
        assertTrue(out.toString().contains("render "), out.toString());
    }

    @Test
    void badVertexIsOneLine(@TempDir Path dir) {
        // vertex 0 of the head is at the back of the skull, outside the face region
        CliException e = assertThrows(CliException.class, () -> teach().run(List.of("--out", dir.toString(), "--vertex", "999999"), System.out, System.err));
        assertFalse(e.getMessage().contains("\n"));
        CliException f = assertThrows(CliException.class, () -> teach().run(List.of("--out", dir.toString(), "--project", dir.resolve("missing.facefit").toString()), System.out, System.err));
        assertTrue(f.getMessage().contains("missing.facefit"), f.getMessage());
    }
}
