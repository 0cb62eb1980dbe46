package org.facefit.ui.doc;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.time.ZoneId;
import java.time.format.DateTimeFormatter;
import java.time.format.DateTimeParseException;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.UUID;
import org.facefit.files.AtomicFiles;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/**
 * The recovery folder: copies of unsaved documents written by {@link Autosave}, so that a crash
 * loses at most the last few seconds of work.
 *
 * <p>Each running FaceFit window is a {@link Session} with an id; its copy is {@code <id>.facefit.json}
 * (an ordinary project file) plus {@code <id>.manifest.json} (original path, time saved, title), both
 * written atomically (temporary file, fsync, rename). While a session is alive it holds a lock on
 * {@code <id>.lock}; copies whose lock nobody holds are left over from a crash ({@link #orphans()}).
 * A clean exit deletes the session's files.
 *
 * <p>The folder: system property {@code facefit.recoveryDir}, else the preference
 * {@code recovery.dir} (node {@code org/facefit/ui}), else {@code ~/.local/share/facefit/recovery}
 * ({@code %LOCALAPPDATA%\FaceFit\recovery} on Windows, {@code ~/Library/Application Support/FaceFit/recovery} on macOS).
 */
public final class RecoveryStore {
    static final String FORMAT = "facefit-recovery";
    static final String PROJECT_SUFFIX = ".facefit.json";
    static final String MANIFEST_SUFFIX = ".manifest.json";
    static final String LOCK_SUFFIX = ".lock";
    private static final ObjectMapper JSON = new ObjectMapper();

    /** A recovery copy found in the folder. */
    public record Entry(String id, Path projectFile, Path manifestFile, Path original, Instant savedAt, String title) {
        /** "head.facefit.json (/home/…/head.facefit.json), saved 2026-12-13 02:40" or "Untitled, saved …". */
        public String describe() {
            String when = savedAt == null ? "unknown time" : DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm:ss", Locale.ROOT)
                    .withZone(ZoneId.systemDefault()).format(savedAt);
            return title + (original != null ? " (" + original + ")" : " (never saved)") + ", autosaved " + when;
        }
    }

    private final Path dir;

    public RecoveryStore(Path dir) {
        this.dir = dir.toAbsolutePath().normalize();
    }

    /** The folder from the system property, the preference or the platform default (see the class comment). */
    public static RecoveryStore atDefaultLocation() {
        return new RecoveryStore(DocumentPrefs.recoveryDir());
    }

    public Path dir() { return dir; }

    /** A new session (files are created on its first write). */
    public Session openSession() {
        return new Session(UUID.randomUUID().toString().substring(0, 8) + "-" + ProcessHandle.current().pid());
    }

    /** Copies left by sessions that are no longer running (a crash), newest first. */
    public List<Entry> orphans() {
        List<Entry> out = new ArrayList<>();
        if (!Files.isDirectory(dir)) return out;
        try (DirectoryStream<Path> ds = Files.newDirectoryStream(dir, "*" + MANIFEST_SUFFIX)) {
            for (Path mf : ds) {
                String name = mf.getFileName().toString();
                String id = name.substring(0, name.length() - MANIFEST_SUFFIX.length());
                if (isAlive(id)) continue;
                Entry e = readEntry(id, mf);
                if (e != null) out.add(e);
            }
        } catch (IOException e) {
            return out;
        }
        out.sort(Comparator.comparing((Entry e) -> e.savedAt() == null ? Instant.EPOCH : e.savedAt()).reversed());
        return out;
    }

    private Entry readEntry(String id, Path mf) {
        Path pf = dir.resolve(id + PROJECT_SUFFIX);
        if (!Files.isRegularFile(pf)) return null;
        try {
            JsonNode n = JSON.readTree(mf.toFile());
            if (!FORMAT.equals(n.path("format").asText())) return null;
            Path original = n.hasNonNull("original") ? Path.of(n.get("original").asText()) : null;
            Instant at = null;
            try {
                at = Instant.parse(n.path("savedAt").asText());
            } catch (DateTimeParseException e) {
                // unknown time
            }
            return new Entry(id, pf, mf, original, at, n.path("title").asText("Untitled"));
        } catch (IOException e) {
            return null;
        }
    }

    /** Whether a running session holds the lock of {@code id}. */
    private boolean isAlive(String id) {
        Path lock = dir.resolve(id + LOCK_SUFFIX);
        if (!Files.exists(lock)) return false;
        try (FileChannel ch = FileChannel.open(lock, StandardOpenOption.WRITE)) {
            FileLock l = ch.tryLock();
            if (l == null) return true;
            l.release();
            return false;
        } catch (OverlappingFileLockException e) {
            return true; // held in this JVM
        } catch (IOException e) {
            return false;
        }
    }

    /** Reads a recovery copy; relative sources resolve against the original file's folder. */
    public Project read(Entry e) throws IOException {
        byte[] bytes = Files.readAllBytes(e.projectFile());
        Path base = e.original() != null ? e.original().toAbsolutePath().getParent() : null;
        return ProjectIO.read(new ByteArrayInputStream(bytes), "recovery copy " + e.projectFile(), base);
    }

    /** Deletes a recovery copy (Discard, or after it was restored). */
    public void discard(Entry e) throws IOException {
        Files.deleteIfExists(e.manifestFile());
        Files.deleteIfExists(e.projectFile());
        Files.deleteIfExists(dir.resolve(e.id() + LOCK_SUFFIX));
    }

    /** Writes {@code bytes} to {@code target}: temporary file in the same folder, fsync, atomic rename. */
    static void writeAtomically(Path target, byte[] bytes) throws IOException {
        AtomicFiles.writeOwnerOnly(target, bytes);
    }

    /** One running window's recovery copy. Thread-safe (writes come from the autosave thread). */
    public final class Session {
        private final String id;
        private FileChannel lockChannel;
        private FileLock lock;
        private boolean written;

        private Session(String id) {
            this.id = id;
        }

        public String id() { return id; }
        public Path projectFile() { return dir.resolve(id + PROJECT_SUFFIX); }
        public Path manifestFile() { return dir.resolve(id + MANIFEST_SUFFIX); }

        /** Whether this session's copy is on disk. */
        public synchronized boolean hasCopy() { return written && Files.exists(manifestFile()); }

        /**
         * Writes the copy: the project JSON first, then the manifest, each atomically — the manifest
         * only ever names a complete project file.
         */
        public synchronized void write(byte[] projectJson, Path original, String title) throws IOException {
            Files.createDirectories(dir);
            if (lock == null) {
                lockChannel = FileChannel.open(dir.resolve(id + LOCK_SUFFIX), StandardOpenOption.CREATE, StandardOpenOption.WRITE);
                lock = lockChannel.tryLock();
            }
            writeAtomically(projectFile(), projectJson);
            ObjectNode m = JSON.createObjectNode();
            m.put("format", FORMAT).put("version", 1).put("project", projectFile().getFileName().toString());
            if (original != null) m.put("original", original.toAbsolutePath().toString());
            else m.putNull("original");
            m.put("title", title).put("savedAt", Instant.now().toString()).put("pid", ProcessHandle.current().pid());
            writeAtomically(manifestFile(), JSON.writerWithDefaultPrettyPrinter().writeValueAsBytes(m));
            written = true;
        }

        /** Removes the copy (the document was saved, or the user chose not to keep it); the session goes on. */
        public synchronized void deleteCopy() throws IOException {
            Files.deleteIfExists(manifestFile());
            Files.deleteIfExists(projectFile());
            written = false;
        }

        /** Clean exit: removes the copy and the lock. */
        public synchronized void close() throws IOException {
            deleteCopy();
            releaseLock();
            Files.deleteIfExists(dir.resolve(id + LOCK_SUFFIX));
        }

        /** What a crash leaves behind: the copy stays, the lock goes (tests simulate a crash with this). */
        synchronized void abandon() throws IOException {
            releaseLock();
        }

        private void releaseLock() throws IOException {
            if (lock != null) {
                lock.release();
                lock = null;
            }
            if (lockChannel != null) {
                lockChannel.close();
                lockChannel = null;
            }
        }
    }
}
