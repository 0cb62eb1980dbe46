package org.facefit.scanner;

import org.facefit.cli.Main;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

/** Bad arguments and files give one line and a non-zero exit, never a stack trace. */
class ScanCliTest {
    record Run(int code, String out, String err) {
    }

    static Run run(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(), err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8), new PrintStream(err, true, StandardCharsets.UTF_8));
        return new Run(code, out.toString(), err.toString());
    }

    static void assertOneLine(Run r, String contains) {
        assertNotEquals(0, r.code());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains(contains), r.err());
        assertFalse(r.err().contains("Exception"), r.err());
    }

    @Test
    void missingPortIsOneLine(@TempDir Path tmp) {
        assertOneLine(run("scan", "--port", tmp.resolve("no-such-tty").toString(), "--out", tmp.resolve("s").toString()), "no serial port");
    }

    @Test
    void badFaultSpecIsOneLine() {
        assertOneLine(run("scanner-sim", "--port", "/dev/null", "--fault", "drop:7"), "--fault");
    }

    @Test
    void fitScanOnPartialScanSaysResume(@TempDir Path tmp) throws Exception {
        ScanStore s = ScanStore.create(tmp.resolve("s"), 8, 4, new Messages.Ident("M", "F", 10, 10, 7, -1, 1, 0));
        s.putRange(new Messages.RangeProfile(0, 4, new boolean[4], new int[4]));
        assertOneLine(run("fit-scan", "--scan", tmp.resolve("s").toString(), "--out", tmp.resolve("p.json").toString()), "--resume");
    }

    @Test
    void resumeWithoutScanIsOneLine(@TempDir Path tmp) {
        assertOneLine(run("scan", "--port", "/dev/null", "--out", tmp.resolve("none").toString(), "--resume"), "no scan in");
    }
}
