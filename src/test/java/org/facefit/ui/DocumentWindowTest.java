package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Component;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Stream;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.DocumentFiles;
import org.facefit.ui.doc.ProjectDocument;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The document through the real window's menus (Xvfb): Save As / Open project with the chooser's
 * answer injected, Undo/Redo items following the history, and the close box asking about unsaved
 * changes.
 */
@Tag("window")
class DocumentWindowTest {
    @TempDir
    Path dir;

    static <T> T edt(Callable<T> c) throws Exception {
        return OnEdt.call(c);
    }

    static JMenuItem item(MainWindow w, String name) {
        JMenuBar bar = w.getJMenuBar();
        for (int i = 0; i < bar.getMenuCount(); i++) {
            JMenu m = bar.getMenu(i);
            for (Component c : m.getMenuComponents()) if (name.equals(c.getName())) return (JMenuItem) c;
        }
        throw new AssertionError("no menu item " + name);
    }

    static void setMesh(ProjectDocument doc, String source) {
        Project p = doc.project();
        String before = p.meshSource();
        p.setMeshSource(source);
        doc.postEdit(new AbstractUndoableEdit() {
            @Override public void undo() { super.undo(); p.setMeshSource(before); }
            @Override public void redo() { super.redo(); p.setMeshSource(source); }
            @Override public String getPresentationName() { return "set mesh"; }
        });
    }

    @Test
    void menusSaveOpenUndoAndClosePrompt() throws Exception {
        Dialogs.use(Dialogs.headless());
        String previousRecoveryDir = System.getProperty("facefit.recoveryDir");
        System.setProperty("facefit.recoveryDir", dir.resolve("recovery").toString());
        MainWindow w = FaceFitApp.open(List.of());
        try {
            Path saved = dir.resolve("p.facefit.json");
            Path[] openAnswer = {null};
            edt(() -> {
                w.documentFiles().setChooser(new DocumentFiles.Chooser() {
                    @Override public Path chooseOpen(Component o, Path f) { return openAnswer[0]; }
                    @Override public Path chooseSave(Component o, Path f, String s) { return saved; }
                });
                assertFalse(w.editMenu().undoAction().isEnabled());
                setMesh(w.document(), "/somewhere/else.obj");
                assertTrue(w.editMenu().undoAction().isEnabled());
                assertTrue(w.getTitle().contains("(unsaved)"), w.getTitle());
                item(w, "edit.undo").doClick();
                assertEquals(Project.EMBEDDED_HEAD, w.document().project().meshSource());
                assertTrue(w.editMenu().redoAction().isEnabled());
                item(w, "edit.redo").doClick();
                assertEquals("/somewhere/else.obj", w.document().project().meshSource());
                item(w, "file.saveAs").doClick();
                return null;
            });
            assertTrue(Files.exists(saved));
            assertEquals("/somewhere/else.obj", ProjectIO.read(saved).meshSource());
            edt(() -> {
                assertFalse(w.getTitle().contains("(unsaved)"), w.getTitle());
                assertTrue(w.getTitle().contains("p.facefit.json"), w.getTitle());
                assertTrue(w.recent().list().contains(saved.toAbsolutePath().normalize()), "projects join the recent files");
                // New (clean document: no prompt), then Open through the menu.
                item(w, "file.newProject").doClick();
                assertTrue(w.document().isUntitled());
                openAnswer[0] = saved;
                item(w, "file.openProject").doClick();
                assertEquals(saved.toAbsolutePath().normalize(), w.document().file().orElseThrow());
                assertEquals("/somewhere/else.obj", w.document().project().meshSource());

                // The close box with unsaved changes: Cancel keeps the window, Don't save closes it.
                setMesh(w.document(), "/again.obj");
                DocumentFiles.Answer[] answer = {DocumentFiles.Answer.CANCEL};
                w.documentFiles().setUnsavedPrompt((o, n, a) -> answer[0]);
                w.requestClose();
                assertTrue(w.isDisplayable(), "Cancel keeps the window open");
                answer[0] = DocumentFiles.Answer.DONT_SAVE;
                w.requestClose();
                assertFalse(w.isDisplayable(), "Don't save closes it");
                return null;
            });
            try (Stream<Path> s = Files.list(dir.resolve("recovery")).filter(p -> !p.toString().endsWith(".lock"))) {
                assertEquals(List.of(), s.toList(), "a clean exit leaves no recovery copy");
            } catch (java.nio.file.NoSuchFileException e) {
                // never written: fine too
            }
        } finally {
            MainWindowFixture.dispose(w);
            if (previousRecoveryDir == null) System.clearProperty("facefit.recoveryDir");
            else System.setProperty("facefit.recoveryDir", previousRecoveryDir);
        }
    }
}
