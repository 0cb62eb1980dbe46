package org.facefit.files;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Files beside each other in one folder written as a unit (a project and the mesh and report it
 * comes with): they are written into a staging folder {@code .KEY.group.PID}; {@link #commit}
 * records their names in a journal there ({@value #JOURNAL}, written atomically) and then moves
 * them into place, the last name last. A kill before the journal leaves the old files untouched;
 * a kill during the moves is rolled forward by the next {@link #begin} for the same key, which also
 * removes staging folders of ended processes that never reached the journal.
 */
public final class FileGroup implements AutoCloseable {
    /** The journal naming the staged files, in the order they are moved. */
    static final String JOURNAL = "files.list";

    private final Path dir;
    private final Path staging;
    private boolean committed;

    private FileGroup(Path dir, Path staging) {
        this.dir = dir;
        this.staging = staging;
    }

    /** Starts a group in {@code dir}: finishes or removes what killed runs with the same key left, then stages afresh. */
    public static FileGroup begin(Path dir, String key) throws IOException {
        Path abs = dir.toAbsolutePath().normalize();
        Files.createDirectories(abs);
        recover(abs, key);
        Path staging = abs.resolve(prefix(key) + ProcessHandle.current().pid());
        OutputFolder.deleteTree(staging);
        Files.createDirectory(staging);
        return new FileGroup(abs, staging);
    }

    /** Where to write the file that ends up as {@code dir/name}. */
    public Path file(String name) {
        if (name.contains("/") || name.equals(JOURNAL)) throw new IllegalArgumentException("not a plain file name: " + name);
        return staging.resolve(name);
    }

    /** Moves the staged files into place, {@code last} after all the others. */
    public void commit(String last) throws IOException {
        List<String> names = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(staging)) {
            for (Path p : s) {
                String n = p.getFileName().toString();
                if (!n.equals(last) && !n.startsWith(".")) names.add(n);
            }
        }
        names.sort(null);
        if (Files.exists(staging.resolve(last))) names.add(last);
        AtomicFiles.syncFolder(staging);
        AtomicFiles.write(staging.resolve(JOURNAL), (String.join("\n", names) + "\n").getBytes(StandardCharsets.UTF_8), true);
        rollForward(staging, dir);
        committed = true;
    }

    /** Removes the staging folder of a group that did not commit: the old files stay as they were. */
    @Override
    public void close() throws IOException {
        if (!committed) OutputFolder.deleteTree(staging);
    }

    private static String prefix(String key) {
        return "." + key + ".group.";
    }

    private static void rollForward(Path staging, Path dir) throws IOException {
        for (String n : Files.readAllLines(staging.resolve(JOURNAL), StandardCharsets.UTF_8)) {
            if (n.isEmpty()) continue;
            Path from = staging.resolve(n);
            if (Files.exists(from)) OutputFolder.move(from, dir.resolve(n));
        }
        AtomicFiles.syncFolder(dir);
        OutputFolder.deleteTree(staging);
    }

    /** Rolls forward the journalled groups of ended processes and deletes their unjournalled ones. */
    static void recover(Path dir, String key) throws IOException {
        String prefix = prefix(key);
        List<Path> found = new ArrayList<>();
        try (DirectoryStream<Path> s = Files.newDirectoryStream(dir, p -> p.getFileName().toString().startsWith(prefix))) {
            for (Path p : s) found.add(p);
        }
        for (Path p : found) {
            long pid;
            try {
                pid = Long.parseLong(p.getFileName().toString().substring(prefix.length()));
            } catch (NumberFormatException e) {
                continue;
            }
            if (ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) continue;
            if (Files.isRegularFile(p.resolve(JOURNAL))) rollForward(p, dir);
            else OutputFolder.deleteTree(p);
        }
        AtomicFiles.removeStale(dir);
    }
}
