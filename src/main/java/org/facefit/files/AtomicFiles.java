package org.facefit.files;

import java.io.BufferedOutputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.channels.FileChannel;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

/**
 * Writes a file so that readers see either the old or the complete new content, even after a kill or
 * a power cut: the data goes to a temporary file in the same folder, is forced to the disk (fsync),
 * and the temporary file is then renamed over the target (an atomic move where the file system offers
 * one, otherwise a plain replacing move); the folder is synced too so the rename itself is durable. A
 * failed write leaves the target untouched.
 *
 * <p>Temporary files are named {@code .NAME.PID.RANDOM.tmp}. A process killed between creating one
 * and renaming it leaves it behind; the next write into that folder removes every such file whose
 * process no longer runs ({@link #removeStale}).
 *
 * <p>The one place in FaceFit that saves files: meshes, PNGs, project files, autosaves and scan steps
 * all go through it. Missing parent folders are created.
 */
public final class AtomicFiles {
    /** Writes content to a stream; may throw IOException. */
    @FunctionalInterface
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    private static final String TMP_SUFFIX = ".tmp";

    private AtomicFiles() {
    }

    public static void write(Path target, Content content) throws IOException {
        write(target, content, false);
    }

    /** Writes bytes atomically and durably. */
    public static void write(Path target, byte[] data, boolean fsync) throws IOException {
        write(target, out -> out.write(data), fsync);
    }

    /**
     * Writes bytes atomically and durably into a file only its owner may read (rw-------),
     * whatever the file it replaces allowed: autosaved recovery copies of a subject's project.
     */
    public static void writeOwnerOnly(Path target, byte[] data) throws IOException {
        writeFile(target, out -> out.write(data), true);
    }

    /**
     * Writes atomically and durably: the data reaches the disk before the rename, so that a power cut
     * leaves the old or the new file, never an empty one. Every write is durable; {@code fsync} names
     * that intent at the call sites that need it most (scans as they arrive).
     */
    public static void write(Path target, Content content, boolean fsync) throws IOException {
        writeFile(target, content, false);
    }

    private static void writeFile(Path target, Content content, boolean ownerOnly) throws IOException {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        Files.createDirectories(dir);
        removeStale(dir, abs.getFileName().toString());
        Path tmp = Files.createTempFile(dir, prefix(abs.getFileName().toString()) + ProcessHandle.current().pid() + ".", TMP_SUFFIX);
        try {
            if (!ownerOnly) keepPermissions(abs, tmp);
            try (FileOutputStream file = new FileOutputStream(tmp.toFile());
                 OutputStream out = new BufferedOutputStream(file, 1 << 16)) {
                content.writeTo(out);
                out.flush();
                file.getChannel().force(true);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
            syncFolder(dir);
        } finally {
            Files.deleteIfExists(tmp);
        }
    }

    private static String prefix(String name) {
        return "." + name + ".";
    }

    /**
     * Deletes the temporary files of earlier writes of {@code name} in {@code dir} whose writing
     * process has ended (killed before its rename); files of running processes are left alone.
     */
    public static void removeStale(Path dir, String name) {
        String prefix = prefix(name);
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, p -> isTemporary(p.getFileName().toString(), prefix))) {
            for (Path p : s) {
                long pid = pidOf(p.getFileName().toString());
                if (pid < 0 || !ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) Files.deleteIfExists(p);
            }
        } catch (IOException | SecurityException e) {
            // a folder that cannot be listed keeps its leftovers; the write itself may still succeed
        }
    }

    /**
     * Deletes every stale temporary file in {@code dir}, whatever its target: those that carry the
     * id of a process that no longer runs (see {@link #removeStale(Path, String)}).
     */
    public static void removeStale(Path dir) {
        if (!Files.isDirectory(dir)) return;
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, p -> isTemporary(p.getFileName().toString(), "."))) {
            for (Path p : s) {
                long pid = pidOf(p.getFileName().toString());
                if (pid > 0 && !ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) Files.deleteIfExists(p);
            }
        } catch (IOException | SecurityException e) {
            // as above
        }
    }

    private static boolean isTemporary(String n, String prefix) {
        return n.startsWith(prefix) && n.endsWith(TMP_SUFFIX) && n.length() > prefix.length() + TMP_SUFFIX.length();
    }

    /** The process id in {@code .NAME.PID.RANDOM.tmp}, or -1 when the name has none. */
    static long pidOf(String n) {
        String rest = n.substring(0, n.length() - TMP_SUFFIX.length());
        int r = rest.lastIndexOf('.');
        int p = r <= 0 ? -1 : rest.lastIndexOf('.', r - 1);
        if (p < 0) return -1;
        try {
            return Long.parseLong(rest.substring(p + 1, r));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    /** Forces a folder's entries (a rename into it) to the disk, where the platform allows it. */
    static void syncFolder(Path dir) {
        try (FileChannel ch = FileChannel.open(dir, StandardOpenOption.READ)) {
            ch.force(true);
        } catch (IOException | UnsupportedOperationException e) {
            // not every platform opens folders; the file itself is already on the disk
        }
    }

    /**
     * Temporary files are created owner-only (rw-------); the result should have the permissions of
     * the file it replaces, or rw-r--r-- (the usual umask result) for a new file.
     */
    static void keepPermissions(Path target, Path tmp) throws IOException {
        PosixFileAttributeView view = Files.getFileAttributeView(tmp, PosixFileAttributeView.class);
        if (view == null) return; // not a POSIX file system
        Set<PosixFilePermission> perms = Files.exists(target)
                ? Files.getPosixFilePermissions(target)
                : PosixFilePermissions.fromString("rw-r--r--");
        view.setPermissions(perms);
    }
}
