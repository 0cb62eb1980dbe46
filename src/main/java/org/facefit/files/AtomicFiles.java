package org.facefit.files;

import java.io.BufferedOutputStream;
import java.io.FileOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.Set;

/**
 * Writes a file so that readers see either the old or the complete new content: the data goes to a
 * temporary file in the same folder, which is then renamed over the target (an atomic move where the
 * file system offers one, otherwise a plain replacing move). A failed write leaves the target untouched.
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

    private AtomicFiles() {
    }

    public static void write(Path target, Content content) throws IOException {
        write(target, content, false);
    }

    /** Writes bytes atomically. */
    public static void write(Path target, byte[] data, boolean fsync) throws IOException {
        write(target, out -> out.write(data), fsync);
    }

    /**
     * Writes bytes atomically and durably (fsync) into a file only its owner may read (rw-------),
     * whatever the file it replaces allowed: autosaved recovery copies of a subject's project.
     */
    public static void writeOwnerOnly(Path target, byte[] data) throws IOException {
        write(target, out -> out.write(data), true, true);
    }

    /**
     * Writes atomically; with {@code fsync} the data reaches the disk before the rename, so that a
     * power cut leaves the old or the new file, never an empty one (used for scans as they arrive).
     */
    public static void write(Path target, Content content, boolean fsync) throws IOException {
        write(target, content, fsync, false);
    }

    private static void write(Path target, Content content, boolean fsync, boolean ownerOnly) throws IOException {
        Path abs = target.toAbsolutePath();
        Path dir = abs.getParent();
        Files.createDirectories(dir);
        Path tmp = Files.createTempFile(dir, "." + abs.getFileName() + ".", ".tmp");
        try {
            if (!ownerOnly) keepPermissions(abs, tmp);
            try (FileOutputStream file = new FileOutputStream(tmp.toFile());
                 OutputStream out = new BufferedOutputStream(file, 1 << 16)) {
                content.writeTo(out);
                out.flush();
                if (fsync) file.getChannel().force(true);
            }
            try {
                Files.move(tmp, abs, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, abs, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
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
