package org.facefit.ui.doc;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import javax.swing.undo.CannotRedoException;
import javax.swing.undo.CannotUndoException;
import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;
import org.facefit.mapping.MappingSession;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.project.ProjectPainting;

/**
 * The application's open document: a {@link Project}, the file it lives in (none while untitled),
 * whether it has unsaved changes, its undo history and the mapping session computed on it.
 *
 * <p>Editors change the project and then {@link #postEdit(UndoableEdit) post} one undoable edit per
 * user gesture (one per drag, not one per mouse event); posting marks the document dirty and
 * notifies the {@linkplain #addListener listeners}. Undoing back to the state last saved makes the
 * document clean again. Changes that are not undoable call {@link #changed(String)} instead.
 *
 * <p>Event thread only (like Swing): the autosave reads the project on the event thread too and
 * writes the bytes elsewhere.
 */
public final class ProjectDocument {
    /** What happened to the document; listeners get one call per change. */
    public enum Change {
        /** The project was replaced (new, open, restore). */
        REPLACED,
        /** The project was edited (an edit posted, undone or redone, or {@link #changed}). */
        EDITED,
        /** Saved: file and/or dirty flag changed, the content did not. */
        SAVED
    }

    /** Told about every change of the document. */
    @FunctionalInterface
    public interface Listener {
        void documentChanged(ProjectDocument doc, Change change);
    }

    private final History undo = new History();
    private final List<Listener> listeners = new CopyOnWriteArrayList<>();
    private Project project;
    private Path file;
    private boolean dirty;
    /** The edit that was last in the undo history when the document was saved (null: the start). */
    private UndoableEdit savedAt;
    /** True when the saved state cannot be reached by undo/redo any more (a non-undoable change came after). */
    private boolean savedStateLost;
    /** Counts every content change; the autosave compares it with the one it wrote. */
    private long revision;
    private MappingSession mappingSession;

    /** A document on the given project, untitled and clean. */
    public ProjectDocument(Project project) {
        this.project = Objects.requireNonNull(project);
        undo.setLimit(500);
    }

    /** A new untitled document on {@link Project#defaultProject()}. */
    public static ProjectDocument untitledDefault() {
        return new ProjectDocument(Project.defaultProject());
    }

    public Project project() { return project; }

    /** The project's file, empty while untitled. */
    public Optional<Path> file() { return Optional.ofNullable(file); }

    public boolean isUntitled() { return file == null; }

    /** Whether there are changes not yet saved to {@link #file()} (an untitled document edited). */
    public boolean isDirty() { return dirty; }

    /** Increases with every content change (edits, undo, redo, replace). */
    public long revision() { return revision; }

    /** "name.facefit.json" or "Untitled". */
    public String displayName() {
        return file == null ? "Untitled" : file.getFileName().toString();
    }

    /**
     * Replaces the document's content (File → New, Open, Restore): clears the undo history and the
     * mapping session. {@code file} may be null (untitled); {@code dirty} is true for a restored
     * recovery copy whose changes were never saved.
     */
    public void replace(Project p, Path file, boolean dirty) {
        this.project = Objects.requireNonNull(p);
        this.file = file == null ? null : file.toAbsolutePath().normalize();
        undo.discardAllEdits();
        savedAt = null;
        savedStateLost = dirty;
        this.dirty = dirty;
        mappingSession = null;
        revision++;
        fire(Change.REPLACED);
    }

    /**
     * Records an edit the caller has already applied to the project: it joins the undo history
     * (one step), the document becomes dirty, listeners hear {@link Change#EDITED}.
     */
    public void postEdit(UndoableEdit edit) {
        Objects.requireNonNull(edit);
        // An edit after an undo drops the redo branch; if the saved state was on it, it is gone.
        if (!savedStateLost && savedAt != null && !isInHistoryBeforeCursor(savedAt)) savedStateLost = true;
        undo.addEdit(edit);
        contentChanged();
    }

    /** A change that cannot be undone (e.g. mapping options applied programmatically): dirty, no history. */
    public void changed(String what) {
        savedStateLost = true;
        contentChanged();
    }

    /**
     * Records an edit that invalidates the history before it (File → Open mesh / Open texture: the
     * earlier edits refer to the old mesh or texture): the history is cleared and {@code edit} is its
     * only step. The document stays dirty until saved (undoing the edit is not known to reach the
     * saved state); listeners hear {@link Change#EDITED}.
     */
    public void postEditDiscardingHistory(UndoableEdit edit) {
        Objects.requireNonNull(edit);
        undo.discardAllEdits();
        savedAt = null;
        savedStateLost = true;
        undo.addEdit(edit);
        contentChanged();
    }

    public boolean canUndo() { return undo.canUndo(); }
    public boolean canRedo() { return undo.canRedo(); }

    /** "Undo move point" (Swing's localized text), or just "Undo". */
    public String undoPresentationName() { return undo.getUndoPresentationName(); }
    public String redoPresentationName() { return undo.getRedoPresentationName(); }

    /** The edit the next {@link #undo()} undoes (it may not be undoable just now, {@link #canUndo()}), or null. */
    public UndoableEdit editToUndo() { return undo.toBeUndone(); }

    /** The edit the next {@link #redo()} redoes, or null. */
    public UndoableEdit editToRedo() { return undo.toBeRedone(); }

    /** Undoes the last edit; does nothing if there is none. */
    public void undo() {
        if (!undo.canUndo()) return;
        try {
            undo.undo();
        } catch (CannotUndoException e) {
            return;
        }
        contentChanged();
    }

    public void redo() {
        if (!undo.canRedo()) return;
        try {
            undo.redo();
        } catch (CannotRedoException e) {
            return;
        }
        contentChanged();
    }

    /** The undo manager itself (for editors that want to inspect it; post through {@link #postEdit}). */
    public UndoManager undoManager() { return undo; }

    /** Writes the project to its file (atomically, {@link ProjectIO#write}); must not be untitled. */
    public void save() throws IOException {
        if (file == null) throw new IllegalStateException("untitled document: use saveAs");
        saveAs(file);
    }

    /**
     * Writes the project to {@code target} atomically; the document then lives there and is clean.
     * Relative mesh/texture sources are rewritten for the new folder so they still name the same files.
     */
    public void saveAs(Path target) throws IOException {
        Path abs = target.toAbsolutePath().normalize();
        String mesh = project.meshSource(), texture = project.textureSource();
        ProjectPainting painting = project.painting().orElse(null);
        project.setMeshSource(rebase(mesh, abs.getParent()));
        project.setTextureSource(rebase(texture, abs.getParent()));
        if (painting != null) project.setPainting(painting.withExample(rebase(painting.example(), abs.getParent())));
        try {
            ProjectIO.write(project, abs);
        } catch (IOException | RuntimeException e) {
            project.setMeshSource(mesh);
            project.setTextureSource(texture);
            project.setPainting(painting);
            throw e;
        }
        project.setBaseDirectory(abs.getParent());
        markSaved(abs);
    }

    /** A source as it must be written in a project file in {@code folder}. */
    private String rebase(String source, Path folder) {
        if (Project.isEmbedded(source)) return source;
        Path p = Path.of(source);
        // Untitled: a relative source has no folder yet; it will be relative to the new file.
        if (p.isAbsolute() || project.baseDirectory() == null) return source;
        Path resolved = project.resolve(source).toAbsolutePath().normalize();
        if (folder.equals(project.baseDirectory())) return source;
        if (resolved.startsWith(folder)) return folder.relativize(resolved).toString().replace('\\', '/');
        return resolved.toString();
    }

    /** After the project was written to {@code target}: the document lives there and is clean. */
    public void markSaved(Path target) {
        file = target.toAbsolutePath().normalize();
        dirty = false;
        savedAt = lastEditBeforeCursor();
        savedStateLost = false;
        fire(Change.SAVED);
    }

    /**
     * The mapping session computed on this project (set by whoever precomputes it, e.g. the editors),
     * or null; cleared when the project is replaced.
     */
    public MappingSession mappingSession() { return mappingSession; }

    /** The mapping session as {@code type}, if one is set and is of that type. */
    public <T> Optional<T> mappingSession(Class<T> type) {
        return type.isInstance(mappingSession) ? Optional.of(type.cast(mappingSession)) : Optional.empty();
    }

    public void setMappingSession(MappingSession session) { mappingSession = session; }

    public void addListener(Listener l) { listeners.add(Objects.requireNonNull(l)); }
    public void removeListener(Listener l) { listeners.remove(l); }

    private void contentChanged() {
        revision++;
        dirty = savedStateLost || lastEditBeforeCursor() != savedAt;
        fire(Change.EDITED);
    }

    private void fire(Change c) {
        for (Listener l : listeners) l.documentChanged(this, c);
    }

    /** The edit the next undo would undo, or null at the start of the history. */
    private UndoableEdit lastEditBeforeCursor() {
        return undo.toBeUndone();
    }

    private boolean isInHistoryBeforeCursor(UndoableEdit e) {
        return undo.isBeforeCursor(e);
    }

    /** An UndoManager that exposes where its cursor is. */
    static final class History extends UndoManager {
        UndoableEdit toBeUndone() { return editToBeUndone(); }

        UndoableEdit toBeRedone() { return editToBeRedone(); }

        boolean isBeforeCursor(UndoableEdit e) {
            UndoableEdit cursor = editToBeUndone();
            if (cursor == null) return false;
            int ci = edits.indexOf(cursor), ei = edits.indexOf(e);
            return ei >= 0 && ei <= ci;
        }
    }
}
