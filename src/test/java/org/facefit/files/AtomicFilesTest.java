package org.facefit.files;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFilesTest {
    @TempDir
    Path dir;

    @Test
    void replacesContentAndLeavesNoTemporaryFile() throws IOException {
        Path f = dir.resolve("a.txt");
        AtomicFiles.write(f, "old".getBytes(StandardCharsets.UTF_8), false);
        AtomicFiles.write(f, "new".getBytes(StandardCharsets.UTF_8), true);
        assertArrayEquals("new".getBytes(StandardCharsets.UTF_8), Files.readAllBytes(f));
        try (Stream<Path> s = Files.list(dir)) {
            assertEquals(1, s.count(), "only the target remains");
        }
    }

    @Test
    void keepsThePermissionsOfTheReplacedFile() throws IOException {
        assumeTrue(Files.getFileAttributeView(dir, PosixFileAttributeView.class) != null, "POSIX file system");
        Path f = dir.resolve("p.txt");
        AtomicFiles.write(f, new byte[] {1}, false);
        assertEquals("rw-r--r--", PosixFilePermissions.toString(Files.getPosixFilePermissions(f)));
        Files.setPosixFilePermissions(f, PosixFilePermissions.fromString("rw-rw----"));
        AtomicFiles.write(f, new byte[] {2}, false);
        assertEquals("rw-rw----", PosixFilePermissions.toString(Files.getPosixFilePermissions(f)));
    }

    @Test
    void ownerOnlyFilesStayOwnerOnlyEvenOverAReadableOne() throws IOException {
        assumeTrue(Files.getFileAttributeView(dir, PosixFileAttributeView.class) != null, "POSIX file system");
        Path f = dir.resolve("recovery.json");
        AtomicFiles.write(f, new byte[] {1}, false);
        AtomicFiles.writeOwnerOnly(f, new byte[] {2});
        assertEquals("rw-------", PosixFilePermissions.toString(Files.getPosixFilePermissions(f)));
        assertArrayEquals(new byte[] {2}, Files.readAllBytes(f));
    }

    /** The id of a process that has ended (started and waited for). */
    private static long deadPid() throws IOException, InterruptedException {
        Process p = new ProcessBuilder("true").start();
        p.waitFor();
        return p.pid();
    }

    @Test
    void temporaryFilesOfEndedProcessesAreRemovedByTheNextWrite() throws Exception {
        long dead = deadPid();
        long alive = ProcessHandle.current().pid();
        Path staleSame = Files.writeString(dir.resolve(".a.txt." + dead + ".123.tmp"), "half");
        Path staleOther = Files.writeString(dir.resolve(".b.png." + dead + ".456.tmp"), "half");
        Path running = Files.writeString(dir.resolve(".c.obj." + alive + ".789.tmp"), "in progress");
        Path users = Files.writeString(dir.resolve(".notes.tmp"), "a user's file");
        AtomicFiles.write(dir.resolve("a.txt"), "x".getBytes(StandardCharsets.UTF_8), false);
        assertEquals(false, Files.exists(staleSame), "the same target's leftover is removed");
        AtomicFiles.removeStale(dir);
        assertEquals(false, Files.exists(staleOther), "any target's leftover of an ended process is removed");
        assertEquals(true, Files.exists(running), "a running process's temporary file stays");
        assertEquals(true, Files.exists(users), "a file without a process id stays");
    }

    @Test
    void pidIsReadFromTheTemporaryName() {
        assertEquals(4242, AtomicFiles.pidOf(".head.obj.4242.998877.tmp"));
        assertEquals(-1, AtomicFiles.pidOf(".notes.tmp"));
    }
}
