package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.undo.AbstractUndoableEdit;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ProjectDocumentTest {
    @TempDir
    Path dir;

    /** Sets the mesh source and posts the undoable edit, like an editor would. */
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
    void newDocumentIsCleanAndUntitled() {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        assertFalse(doc.isDirty());
        assertTrue(doc.isUntitled());
        assertEquals("Untitled", doc.displayName());
        assertFalse(doc.canUndo());
        assertFalse(doc.canRedo());
    }

    @Test
    void editMakesDirtyAndUndoToSavedStateMakesClean() throws Exception {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        Path f = dir.resolve("a.facefit.json");
        doc.saveAs(f);
        assertFalse(doc.isDirty());
        setMesh(doc, "a.obj");
        assertTrue(doc.isDirty());
        assertTrue(doc.canUndo());
        assertTrue(doc.undoPresentationName().endsWith("set mesh"), doc.undoPresentationName());
        doc.undo();
        assertEquals(Project.EMBEDDED_HEAD, doc.project().meshSource());
        assertFalse(doc.isDirty(), "back at the saved state");
        assertTrue(doc.canRedo());
        doc.redo();
        assertEquals("a.obj", doc.project().meshSource());
        assertTrue(doc.isDirty());
        doc.save();
        assertFalse(doc.isDirty());
        assertEquals("a.obj", ProjectIO.read(f).meshSource());
        doc.undo();
        assertTrue(doc.isDirty(), "undo past the save differs from the file");
        doc.redo();
        assertFalse(doc.isDirty());
    }

    @Test
    void editAfterUndoLosesTheSavedBranch() throws Exception {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        setMesh(doc, "a.obj");
        setMesh(doc, "b.obj");
        doc.saveAs(dir.resolve("x.json"));
        doc.undo();
        setMesh(doc, "c.obj");
        assertFalse(doc.canRedo());
        doc.undo();
        assertEquals("a.obj", doc.project().meshSource());
        assertTrue(doc.isDirty(), "the saved state (b.obj) cannot be reached any more");
    }

    @Test
    void nonUndoableChangeStaysDirtyThroughUndo() {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        setMesh(doc, "a.obj");
        doc.changed("mapping options");
        doc.undo();
        assertTrue(doc.isDirty());
    }

    @Test
    void listenersHearEveryChangeAndReplaceClearsHistory() throws Exception {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        List<ProjectDocument.Change> heard = new ArrayList<>();
        doc.addListener((d, c) -> heard.add(c));
        setMesh(doc, "a.obj");
        doc.undo();
        doc.redo();
        doc.saveAs(dir.resolve("y.json"));
        doc.setMappingSession(new org.facefit.mapping.MappingSession(doc.project(), org.facefit.data.EmbeddedData.genericHead(), 512, 512));
        assertTrue(doc.mappingSession(org.facefit.mapping.MappingSession.class).isPresent());
        doc.replace(Project.empty(), null, false);
        assertEquals(List.of(ProjectDocument.Change.EDITED, ProjectDocument.Change.EDITED, ProjectDocument.Change.EDITED,
                ProjectDocument.Change.SAVED, ProjectDocument.Change.REPLACED), heard);
        assertFalse(doc.canUndo());
        assertTrue(doc.isUntitled());
        assertEquals(null, doc.mappingSession(), "a new project has no mapping yet");
    }

    @Test
    void saveAsElsewhereKeepsRelativeSourcesPointingAtTheSameFiles() throws Exception {
        Path a = Files.createDirectories(dir.resolve("a"));
        Path b = Files.createDirectories(dir.resolve("b"));
        Files.writeString(a.resolve("head.obj"), "v 0 0 0\n");
        Project p = Project.empty();
        p.setMeshSource("head.obj");
        p.setBaseDirectory(a);
        ProjectDocument doc = new ProjectDocument(p);
        doc.saveAs(b.resolve("moved.facefit.json"));
        Project back = ProjectIO.read(b.resolve("moved.facefit.json"));
        assertEquals(a.resolve("head.obj").toAbsolutePath().normalize(), back.resolve(back.meshSource()).toAbsolutePath().normalize());
        assertEquals(Project.EMBEDDED_PORTRAIT, back.textureSource());
    }

    @Test
    void anEditThatDiscardsTheHistoryIsItsOnlyStepAndDirtyUntilSaved() throws Exception {
        ProjectDocument doc = new ProjectDocument(Project.empty());
        Path f = dir.resolve("d.facefit.json");
        doc.saveAs(f);
        setMesh(doc, "a.obj");
        setMesh(doc, "b.obj");
        List<ProjectDocument.Change> heard = new ArrayList<>();
        doc.addListener((d, c) -> heard.add(c));
        long r = doc.revision();
        Project p = doc.project();
        p.setTextureSource("b.png");
        doc.postEditDiscardingHistory(new AbstractUndoableEdit() {
            @Override public void undo() { super.undo(); p.setTextureSource(Project.EMBEDDED_PORTRAIT); }
            @Override public void redo() { super.redo(); p.setTextureSource("b.png"); }
        });
        assertTrue(doc.isDirty());
        assertTrue(doc.revision() > r, "the autosave sees a new revision");
        assertEquals(List.of(ProjectDocument.Change.EDITED), heard);
        doc.undo();
        assertEquals(Project.EMBEDDED_PORTRAIT, p.textureSource());
        assertFalse(doc.canUndo(), "the edits before it are gone");
        assertEquals("b.obj", p.meshSource());
        assertTrue(doc.isDirty(), "still dirty: the saved state is not known to be reached");
        doc.redo();
        doc.save();
        assertFalse(doc.isDirty());
        assertEquals("b.png", ProjectIO.read(f).textureSource());
    }
}
