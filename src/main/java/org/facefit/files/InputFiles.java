package org.facefit.files;

import java.io.IOException;
import java.io.InputStream;
import java.nio.channels.FileChannel;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.nio.file.attribute.BasicFileAttributes;

/**
 * The one check every file FaceFit reads passes before it is opened: it must be a regular file.
 * Opening a FIFO blocks until some other process writes to it, a device such as {@code /dev/zero}
 * never ends, and a folder fails with a message that names no file; all three are refused here with
 * one line naming the path ({@link NotRegularFileException}).
 */
public final class InputFiles {
    private InputFiles() {
    }

    /** Thrown for a path that exists but is no regular file; the message is "PATH: is a folder, not a file". */
    public static final class NotRegularFileException extends FileSystemException {
        private static final long serialVersionUID = 1L;

        public NotRegularFileException(Path file, String what) {
            super(file.toString(), null, "is " + what + ", not a regular file");
        }
    }

    /**
     * Returns {@code file} when it is a regular file (after following links).
     *
     * @throws NoSuchFileException      it does not exist
     * @throws NotRegularFileException a folder, FIFO, device or socket
     */
    public static Path requireRegularFile(Path file) throws IOException {
        BasicFileAttributes a;
        try {
            a = Files.readAttributes(file, BasicFileAttributes.class);
        } catch (NoSuchFileException e) {
            throw new NoSuchFileException(file.toString(), null, "no such file");
        }
        if (a.isRegularFile()) return file;
        throw new NotRegularFileException(file, a.isDirectory() ? "a folder" : kind(file));
    }

    /** What a non-regular, non-folder path is, as far as the platform tells. */
    private static String kind(Path file) {
        try {
            int mode = (Integer) Files.getAttribute(file, "unix:mode");
            return switch (mode & 0170000) {
                case 0010000 -> "a FIFO (named pipe)";
                case 0020000, 0060000 -> "a device";
                case 0140000 -> "a socket";
                default -> "a special file";
            };
        } catch (IOException | UnsupportedOperationException | IllegalArgumentException | ClassCastException e) {
            return "a special file";
        }
    }

    /** Opens a regular file for reading (checked first). */
    public static InputStream newInputStream(Path file) throws IOException {
        return Files.newInputStream(requireRegularFile(file));
    }

    /** Opens a regular file as a read-only channel (checked first). */
    public static FileChannel openChannel(Path file) throws IOException {
        return FileChannel.open(requireRegularFile(file), StandardOpenOption.READ);
    }

    /** All bytes of a regular file (checked first). */
    public static byte[] readAllBytes(Path file) throws IOException {
        return Files.readAllBytes(requireRegularFile(file));
    }
}
