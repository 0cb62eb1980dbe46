package org.facefit.files;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

/**
 * A command's output folder written as a whole: the files go into a sibling staging folder
 * ({@code .NAME.partial.PID}), and {@link #commit} swaps it in for the old folder with two renames.
 * A kill at any moment leaves the old result or the new one, never a folder mixing two runs; the
 * next {@link #begin} finishes or undoes a swap a kill interrupted and removes staging folders of
 * processes that ended.
 *
 * <p>An existing folder FaceFit did not write (no {@value #MARKER} in it: the user's own folder,
 * perhaps the working folder) is not replaced whole: the new files are then moved into it one by
 * one, each atomically, after all of them are complete.
 */
public final class OutputFolder implements AutoCloseable {
    /** The file that marks a folder as a complete FaceFit output. */
    public static final String MARKER = ".facefit-output";

    private final Path target;
    private final Path staging;
    private boolean committed;

    private OutputFolder(Path target, Path staging) {
        this.target = target;
        this.staging = staging;
    }

    /** Starts writing {@code target}: recovers an interrupted swap, then creates a fresh staging folder. */
    public static OutputFolder begin(Path target) throws IOException {
        Path abs = target.toAbsolutePath().normalize();
        Path parent = abs.getParent();
        if (parent == null) throw new IOException(target + ": cannot write a whole file system root as an output folder");
        Files.createDirectories(parent);
        recover(abs);
        Path staging = parent.resolve("." + abs.getFileName() + ".partial." + ProcessHandle.current().pid());
        deleteTree(staging);
        Files.createDirectory(staging);
        return new OutputFolder(abs, staging);
    }

    /** Where the files go until {@link #commit}. */
    public Path dir() {
        return staging;
    }

    /** The folder the files end up in. */
    public Path target() {
        return target;
    }

    /** Makes the staged files the output: a swap of whole folders, or atomic moves into a foreign folder. */
    public void commit() throws IOException {
        AtomicFiles.write(staging.resolve(MARKER), ("FaceFit output, pid " + ProcessHandle.current().pid() + "\n").getBytes(), true);
        AtomicFiles.syncFolder(staging);
        if (Files.isDirectory(target) && !isOurs(target)) {
            List<Path> files = new ArrayList<>();
            try (DirectoryStream<Path> s = Files.newDirectoryStream(staging)) {
                for (Path p : s) if (!p.getFileName().toString().equals(MARKER)) files.add(p);
            }
            for (Path p : files) move(p, target.resolve(p.getFileName().toString()));
            AtomicFiles.syncFolder(target);
            deleteTree(staging);
        } else {
            Path old = oldName(target);
            if (Files.exists(target)) move(target, old);
            move(staging, target);
            AtomicFiles.syncFolder(target.getParent());
            deleteTree(old);
        }
        committed = true;
    }

    /** Removes the staging folder of a run that did not commit (an error): the old output stays as it was. */
    @Override
    public void close() throws IOException {
        if (!committed) deleteTree(staging);
    }

    private static Path oldName(Path target) {
        return target.resolveSibling("." + target.getFileName() + ".old." + ProcessHandle.current().pid());
    }

    /**
     * Finishes what killed runs left beside {@code target}: a swap cut between its two renames (the
     * target gone, an old copy and a complete staging folder there) is completed; staging folders
     * and old copies of processes that ended are removed.
     */
    static void recover(Path target) throws IOException {
        String name = target.getFileName().toString();
        Path parent = target.getParent();
        List<Path> partial = new ArrayList<>(), old = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(parent, "." + name + ".*")) {
            for (Path p : s) {
                String n = p.getFileName().toString();
                long pid = pid(n);
                if (pid < 0 || ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) continue;
                if (n.startsWith("." + name + ".partial.")) partial.add(p);
                else if (n.startsWith("." + name + ".old.")) old.add(p);
            }
        }
        if (!Files.exists(target)) {
            Path complete = partial.stream().filter(p -> Files.exists(p.resolve(MARKER))).findFirst().orElse(null);
            if (complete != null) {
                move(complete, target);
                partial.remove(complete);
            } else if (!old.isEmpty()) {
                move(old.get(0), target);
                old.remove(0);
            }
        }
        for (Path p : partial) deleteTree(p);
        for (Path p : old) deleteTree(p);
        if (Files.isDirectory(target)) AtomicFiles.removeStale(target);
    }

    private static long pid(String n) {
        int dot = n.lastIndexOf('.');
        try {
            return Long.parseLong(n.substring(dot + 1));
        } catch (NumberFormatException e) {
            return -1;
        }
    }

    private static boolean isOurs(Path dir) {
        return Files.exists(dir.resolve(MARKER));
    }

    static void move(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(from, to, StandardCopyOption.REPLACE_EXISTING);
        }
    }

    static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p)) return;
        try (Stream<Path> s = Files.walk(p)) {
            for (Path q : s.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(q);
        } catch (UncheckedIOException e) {
            throw e.getCause();
        }
    }
}
