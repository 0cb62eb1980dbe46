package org.facefit.scanner;

import org.facefit.cli.Main;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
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

    /** A partial raw scan beside an older points.ply: fit-scan must not fit to points of another scan. */
    @Test
    void fitScanOnPartialScanBesideOldPointsSaysResume(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("s");
        ScanStore s = ScanStore.create(dir, 8, 4, new Messages.Ident("M", "F", 10, 10, 7, -1, 1, 0));
        s.putRange(new Messages.RangeProfile(0, 4, new boolean[4], new int[4]));
        PointCloudFiles.writePly(new double[90], new int[30], dir.resolve("points.ply"));
        assertOneLine(run("fit-scan", "--scan", dir.toString(), "--out", tmp.resolve("p.json").toString()), "is partial");
    }

    /** A new scan into a folder holding another scan's files only would mix two scans: refused; --discard replaces them. */
    @Test
    void aNewScanBesideAnotherScansFilesIsRefused(@TempDir Path tmp) throws Exception {
        Path dir = tmp.resolve("s");
        Files.createDirectories(dir);
        PointCloudFiles.writePly(new double[90], new int[30], dir.resolve("points.ply"));
        Files.writeString(dir.resolve("scan.json"), "{}");
        assertOneLine(run("scan", "--port", "/dev/null", "--out", dir.toString()),
                "holds the files of another scan (points.ply, scan.json)");
        // --discard removes them (and then fails on the port, which is no scanner)
        Run r = run("scan", "--port", tmp.resolve("no-such-tty").toString(), "--out", dir.toString(), "--discard");
        assertNotEquals(0, r.code());
        assertTrue(r.err().contains("discarded"), r.err());
        assertFalse(Files.exists(dir.resolve("points.ply")) || Files.exists(dir.resolve("scan.json")), "the old scan's files are gone");
    }

    @Test
    void resumeWithoutScanIsOneLine(@TempDir Path tmp) {
        assertOneLine(run("scan", "--port", "/dev/null", "--out", tmp.resolve("none").toString(), "--resume"), "no scan in");
    }
}
