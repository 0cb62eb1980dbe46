package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.ui.OnEdt;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Save/open, the unsaved-changes prompt, autosave and recovery, headless: the dialogs' answers are
 * injected; files, the recovery folder and the Swing timers are real.
 */
class DocumentFilesTest {
    static final long WAIT_MS = 10_000;
    /** Large interval: the timer never fires during a test unless the test wants it. */
    static final int NEVER_S = 3600;

    @TempDir
    Path dir;

    /** What the window would be told. */
    static final class Recorder implements DocumentFiles.Host {
        final List<String> errors = new ArrayList<>();
        final List<Project> shown = new ArrayList<>();
        final List<Path> recent = new ArrayList<>();
        String status = "";

        @Override public void showProject(Project p) { shown.add(p); }
        @Override public void rememberRecent(Path f) { recent.add(f); }
        @Override public void status(String m) { status = m; }
        @Override public void error(String t, String m) { errors.add(m); }
    }

    /** A chooser that answers with fixed paths. */
    static DocumentFiles.Chooser answering(Path open, Path save) {
        return new DocumentFiles.Chooser() {
            @Override public Path chooseOpen(Component o, Path f) { return open; }
            @Override public Path chooseSave(Component o, Path f, String s) { return save; }
        };
    }

    static <T> T edt(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }

    DocumentFiles files(Recorder host, int autosaveS, int burst) throws Exception {
        return edt(() -> new DocumentFiles(null, new ProjectDocument(Project.defaultProject()), host,
                new RecoveryStore(dir.resolve("recovery")), autosaveS, burst).start());
    }

    static List<Path> listing(Path d) throws Exception {
        if (!Files.isDirectory(d)) return List.of();
        try (Stream<Path> s = Files.list(d)) {
            return s.sorted().toList();
        }
    }

    @Test
    void saveAsThenOpenRoundTrip() throws Exception {
        Recorder host = new Recorder();
        DocumentFiles f = files(host, NEVER_S, 100);
        Path target = dir.resolve("alice");
        f.setChooser(answering(null, target));
        edt(() -> {
            ProjectDocumentTest.setMesh(f.document(), "alice.obj");
            return null;
        });
        assertTrue(edt(f::save), "untitled Save goes to Save As");
        Path written = dir.resolve("alice" + DocumentFiles.EXTENSION);
        assertEquals(written, f.document().file().orElseThrow());
        assertFalse(f.document().isDirty());
        assertEquals(List.of(written), host.recent);

        DocumentFiles g = files(new Recorder(), NEVER_S, 100);
        g.setChooser(answering(written, null));
        assertTrue(edt(g::openChosen));
        assertEquals("alice.obj", g.document().project().meshSource());
        assertEquals(ProjectIO.toJson(f.document().project()), ProjectIO.toJson(g.document().project()));
        assertFalse(g.document().isDirty());
    }

    @Test
    void badProjectFileIsOneClearMessage() throws Exception {
        Path bad = dir.resolve("bad.facefit.json");
        Files.writeString(bad, "{\n  \"format\": \"facefit-project\",\n  \"version\": 1,\n  \"mesh\": \n}\n");
        Recorder host = new Recorder();
        DocumentFiles f = files(host, NEVER_S, 100);
        assertFalse(edt(() -> f.open(bad)));
        assertEquals(1, host.errors.size());
        String m = host.errors.get(0);
        assertTrue(m.contains("bad.facefit.json:5:1"), m);
        assertFalse(m.contains("\n") || m.contains("Exception") || m.contains("\tat "), m);
        assertTrue(f.document().isUntitled(), "the open document is unchanged");
    }

    @Test
    void unsavedPromptAnswersDecide() throws Exception {
        Recorder host = new Recorder();
        DocumentFiles f = files(host, NEVER_S, 100);
        List<String> asked = new ArrayList<>();
        DocumentFiles.Answer[] answer = {DocumentFiles.Answer.CANCEL};
        f.setUnsavedPrompt((o, name, action) -> {
            asked.add(name + "|" + action);
            return answer[0];
        });
        assertTrue(edt(() -> f.confirmUnsaved("closing")), "a clean document is not asked about");
        assertTrue(asked.isEmpty());
        edt(() -> {
            ProjectDocumentTest.setMesh(f.document(), "x.obj");
            return null;
        });
        assertFalse(edt(f::newProject), "Cancel keeps the document");
        assertEquals("x.obj", f.document().project().meshSource());
        assertEquals(List.of("Untitled|starting a new project"), asked);

        answer[0] = DocumentFiles.Answer.SAVE;
        f.setChooser(answering(null, null)); // the Save As chooser is cancelled: nothing saved, nothing lost
        assertFalse(edt(() -> f.confirmUnsaved("closing")));
        assertTrue(f.document().isDirty());

        Path target = dir.resolve("x.facefit.json");
        f.setChooser(answering(null, target));
        assertTrue(edt(() -> f.confirmUnsaved("closing")), "Save then go on");
        assertTrue(Files.exists(target));
        assertFalse(f.document().isDirty());

        edt(() -> {
            ProjectDocumentTest.setMesh(f.document(), "y.obj");
            return null;
        });
        answer[0] = DocumentFiles.Answer.DONT_SAVE;
        assertTrue(edt(f::newProject));
        assertEquals(Project.EMBEDDED_HEAD, f.document().project().meshSource());
        assertEquals("x.obj", ProjectIO.read(target).meshSource(), "Don't save leaves the file alone");
    }

    @Test
    void autosaveWritesAfterABurstOfEditsAndRecoveryRestoresAfterACrash() throws Exception {
        Path original = dir.resolve("bob.facefit.json");
        Recorder host = new Recorder();
        DocumentFiles f = files(host, NEVER_S, 3);
        f.setChooser(answering(null, original));
        assertTrue(edt(f::saveAs));
        for (int i = 1; i <= 3; i++) {
            int n = i;
            edt(() -> {
                ProjectDocumentTest.setMesh(f.document(), "edit" + n + ".obj");
                return null;
            });
        }
        // The burst of 3 edits schedules a write soon (interval is an hour): wait for the manifest.
        RecoveryStore.Session s = f.autosave().session();
        long until = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(WAIT_MS);
        while (!Files.exists(s.manifestFile()) && System.nanoTime() < until) Thread.sleep(20);
        f.autosave().flush();
        assertTrue(Files.exists(s.manifestFile()), "autosaved after the burst");
        assertEquals("edit3.obj", ProjectIO.read(s.projectFile()).meshSource());
        for (Path p : listing(dir.resolve("recovery"))) assertFalse(p.toString().endsWith(".tmp"), "no temporary left: " + p);
        assertTrue(new RecoveryStore(dir.resolve("recovery")).orphans().isEmpty(), "a live session's copy is not offered");
        assertEquals(Project.EMBEDDED_HEAD, ProjectIO.read(original).meshSource(), "the project file itself is not touched by the autosave");

        // Crash: the process dies, its lock goes, the copy stays.
        f.autosave().simulateCrash();

        Recorder host2 = new Recorder();
        DocumentFiles g = files(host2, NEVER_S, 3);
        List<RecoveryStore.Entry> offered = new ArrayList<>();
        g.setRecoveryPrompt((o, entries) -> {
            offered.addAll(entries);
            return new DocumentFiles.RecoveryChoice(DocumentFiles.RecoveryChoice.Action.RESTORE, entries.get(0));
        });
        edt(() -> {
            g.offerRecovery();
            return null;
        });
        assertEquals(1, offered.size());
        assertEquals(original.toAbsolutePath(), offered.get(0).original());
        assertEquals("edit3.obj", g.document().project().meshSource());
        assertTrue(g.document().isDirty(), "restored work is unsaved until saved");
        assertEquals(original.toAbsolutePath().normalize(), g.document().file().orElseThrow());
        assertEquals(1, host2.shown.size());
        assertFalse(Files.exists(offered.get(0).manifestFile()), "the crashed session's copy is gone");
        assertTrue(Files.exists(g.autosave().session().manifestFile()), "the restored work is safe in this session's copy");

        // Clean exit (Don't save): no recovery files remain.
        g.setUnsavedPrompt((o, n, a) -> DocumentFiles.Answer.DONT_SAVE);
        assertTrue(edt(g::requestClose));
        assertEquals(List.of(), listing(dir.resolve("recovery")));
    }

    @Test
    void laterKeepsTheCopyAndDiscardDeletesIt() throws Exception {
        DocumentFiles f = files(new Recorder(), NEVER_S, 100);
        edt(() -> {
            ProjectDocumentTest.setMesh(f.document(), "z.obj");
            f.autosave().saveNow();
            return null;
        });
        f.autosave().simulateCrash();
        DocumentFiles g = files(new Recorder(), NEVER_S, 100);
        g.setRecoveryPrompt((o, e) -> new DocumentFiles.RecoveryChoice(DocumentFiles.RecoveryChoice.Action.LATER, null));
        edt(() -> {
            g.offerRecovery();
            return null;
        });
        assertEquals(1, g.recoveryStore().orphans().size(), "Later keeps it");
        assertEquals(Project.EMBEDDED_HEAD, g.document().project().meshSource(), "Later restores nothing");
        g.setRecoveryPrompt((o, e) -> new DocumentFiles.RecoveryChoice(DocumentFiles.RecoveryChoice.Action.DISCARD, e.get(0)));
        edt(() -> {
            g.offerRecovery();
            return null;
        });
        assertTrue(g.recoveryStore().orphans().isEmpty(), "Discard deletes it");
    }

    @Test
    void savingDeletesTheRecoveryCopy() throws Exception {
        DocumentFiles f = files(new Recorder(), NEVER_S, 100);
        f.setChooser(answering(null, dir.resolve("c.facefit.json")));
        edt(() -> {
            ProjectDocumentTest.setMesh(f.document(), "c.obj");
            f.autosave().saveNow();
            return null;
        });
        f.autosave().flush();
        assertTrue(Files.exists(f.autosave().session().manifestFile()));
        assertTrue(edt(f::save));
        f.autosave().flush();
        assertFalse(Files.exists(f.autosave().session().manifestFile()), "saved: nothing to recover");
        assertFalse(Files.exists(f.autosave().session().projectFile()));
    }
}
