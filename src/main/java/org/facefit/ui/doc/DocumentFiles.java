package org.facefit.ui.doc;

import java.awt.Component;
import java.io.File;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.JFileChooser;
import javax.swing.JList;
import javax.swing.JOptionPane;
import javax.swing.JScrollPane;
import javax.swing.ListSelectionModel;
import javax.swing.filechooser.FileNameExtensionFilter;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;

/**
 * File → New project, Open project…, Save, Save As…, the unsaved-changes prompt, and recovery after
 * a crash — for one {@link ProjectDocument}. Dialogs are behind small interfaces ({@link Chooser},
 * {@link UnsavedPrompt}, {@link RecoveryPrompt}) so tests inject the answers. Event thread only.
 */
public final class DocumentFiles {
    /** The answer to "Save changes to X before …?". */
    public enum Answer { SAVE, DONT_SAVE, CANCEL }

    /** Picks project files; null = the user cancelled. */
    public interface Chooser {
        Path chooseOpen(Component owner, Path folder);

        Path chooseSave(Component owner, Path folder, String suggestedName);
    }

    /** Asks whether to save the changes before {@code action} ("closing", "opening another project"). */
    @FunctionalInterface
    public interface UnsavedPrompt {
        Answer ask(Component owner, String documentName, String action);
    }

    /** What to do with recovery copies found at start. */
    public record RecoveryChoice(Action action, RecoveryStore.Entry entry) {
        public enum Action { RESTORE, DISCARD, LATER }
    }

    @FunctionalInterface
    public interface RecoveryPrompt {
        RecoveryChoice ask(Component owner, List<RecoveryStore.Entry> entries);
    }

    /** What the window does for the document: show a project's mesh and texture, remember files, tell the user. */
    public interface Host {
        /** The document got a new project (new, open, restore): show its mesh and texture. */
        void showProject(Project p);

        void rememberRecent(Path projectFile);

        void status(String message);

        void error(String title, String message);

        /** Every point of the document's new project was suggested (New from photo…): the views mark them so. */
        default void pointsSuggested(Project p) { }
    }

    public static final String EXTENSION = ".facefit.json";

    private final Component owner;
    private final ProjectDocument doc;
    private final Host host;
    private final RecoveryStore store;
    private final Autosave autosave;
    private Chooser chooser = new SwingChooser();
    private UnsavedPrompt unsavedPrompt = DocumentFiles::askUnsaved;
    private RecoveryPrompt recoveryPrompt = DocumentFiles::askRecovery;
    private Path lastFolder;

    /** Wires the document to the recovery folder {@code store} with the given autosave timing; call {@link #start()}. */
    public DocumentFiles(Component owner, ProjectDocument doc, Host host, RecoveryStore store, int autosaveSeconds, int burstEdits) {
        this.owner = owner;
        this.doc = doc;
        this.host = host;
        this.store = store;
        this.autosave = new Autosave(doc, store.openSession(), autosaveSeconds, burstEdits);
        autosave.onProblem(m -> host.status("Autosave: " + m));
    }

    /** With the preferences' recovery folder and interval. */
    public DocumentFiles(Component owner, ProjectDocument doc, Host host) {
        this(owner, doc, host, RecoveryStore.atDefaultLocation(), DocumentPrefs.autosaveSeconds(), DocumentPrefs.BURST_EDITS);
    }

    public DocumentFiles start() {
        autosave.start();
        return this;
    }

    public void setChooser(Chooser c) { chooser = c; }
    public void setUnsavedPrompt(UnsavedPrompt p) { unsavedPrompt = p; }
    public void setRecoveryPrompt(RecoveryPrompt p) { recoveryPrompt = p; }
    public ProjectDocument document() { return doc; }
    public Autosave autosave() { return autosave; }
    public RecoveryStore recoveryStore() { return store; }

    /** File → New project: the default project, untitled (after the unsaved-changes prompt). */
    public boolean newProject() {
        if (!confirmUnsaved("starting a new project")) return false;
        doc.replace(Project.defaultProject(), null, false);
        host.showProject(doc.project());
        host.status("New project");
        return true;
    }

    /**
     * File → New from photo…: after the unsaved-changes prompt, the default project on {@code photo}
     * with every texture point suggested ({@link NewFromPhoto}); the result is an untitled, unsaved
     * document. Returns the task (null when the prompt was declined).
     */
    public LongTask<Project> newFromPhoto(Path photo) {
        if (!confirmUnsaved("starting a project from a photo")) return null;
        return NewFromPhoto.start(owner, photo, p -> {
            doc.replace(p, null, true);
            host.pointsSuggested(doc.project());
            host.showProject(doc.project());
            host.status("New project from " + photo.getFileName() + ": " + p.correspondences().size()
                    + " points suggested — review them");
        }, message -> {
            host.error("Could not suggest points", message);
        });
    }

    /** File → Open project…: the chooser, then {@link #open(Path)}. */
    public boolean openChosen() {
        if (!confirmUnsaved("opening another project")) return false;
        Path p = chooser.chooseOpen(owner, ProjectFolder.of(doc, lastFolder));
        return p != null && read(p);
    }

    /** Opens a project file (after the unsaved-changes prompt); a bad file is one clear message. */
    public boolean open(Path file) {
        if (!confirmUnsaved("opening " + file.getFileName())) return false;
        return read(file);
    }

    private boolean read(Path file) {
        Project p;
        try {
            p = ProjectIO.read(file);
        } catch (IOException | RuntimeException e) {
            host.error("Could not open project", Errors.describe(e));
            host.status("Could not open " + file.getFileName());
            return false;
        }
        lastFolder = file.toAbsolutePath().getParent();
        doc.replace(p, file, false);
        host.rememberRecent(file);
        host.showProject(p);
        List<String> problems = p.problems();
        host.status("Opened " + file.getFileName()
                + (problems.isEmpty() ? "" : " — " + problems.size() + " problem(s): " + problems.get(0)));
        return true;
    }

    /** File → Save: to the document's file, or Save As… when untitled. False if not saved. */
    public boolean save() {
        if (doc.isUntitled()) return saveAs();
        return writeTo(doc.file().get());
    }

    /** File → Save As…: the chooser, then an atomic write. False if cancelled or failed. */
    public boolean saveAs() {
        String suggested = doc.isUntitled() ? "untitled" + EXTENSION : doc.displayName();
        Path p = chooser.chooseSave(owner, ProjectFolder.of(doc, lastFolder), suggested);
        if (p == null) return false;
        String n = p.getFileName().toString().toLowerCase(Locale.ROOT);
        if (!n.endsWith(".json")) p = p.resolveSibling(p.getFileName() + EXTENSION);
        return writeTo(p);
    }

    private boolean writeTo(Path p) {
        try {
            doc.saveAs(p);
        } catch (IOException | RuntimeException e) {
            host.error("Could not save project", p + ": " + Errors.describe(e));
            return false;
        }
        lastFolder = p.toAbsolutePath().getParent();
        host.rememberRecent(p);
        host.status("Saved " + p.getFileName());
        return true;
    }

    /**
     * If the document has unsaved changes, asks Save / Don't save / Cancel. True when the caller may
     * go on (saved, or the user chose not to), false on Cancel or a failed save.
     */
    public boolean confirmUnsaved(String action) {
        if (!doc.isDirty()) return true;
        Answer a = unsavedPrompt.ask(owner, doc.displayName(), action);
        return switch (a) {
            case SAVE -> save();
            case DONT_SAVE -> true;
            case CANCEL -> false;
        };
    }

    /**
     * The window is closing (close box, File → Quit): the prompt, then a clean exit (the recovery
     * copy is deleted). True if the window may close.
     */
    public boolean requestClose() {
        if (!confirmUnsaved("closing")) return false;
        autosave.cleanExit();
        return true;
    }

    /**
     * At start: if copies from a crashed session exist, asks Restore / Discard / Later (Later keeps
     * them for the next start). Restoring opens the copy as a dirty document named after its original
     * file; the old copy is deleted once this session has written its own.
     */
    public void offerRecovery() {
        List<RecoveryStore.Entry> found = store.orphans();
        if (found.isEmpty()) return;
        RecoveryChoice c = recoveryPrompt.ask(owner, found);
        if (c == null || c.action() == RecoveryChoice.Action.LATER) {
            host.status(found.size() + " recovery cop" + (found.size() == 1 ? "y" : "ies") + " kept in " + store.dir());
            return;
        }
        List<RecoveryStore.Entry> targets = c.entry() != null ? List.of(c.entry()) : found;
        if (c.action() == RecoveryChoice.Action.DISCARD) {
            for (RecoveryStore.Entry e : targets) {
                try {
                    store.discard(e);
                } catch (IOException ex) {
                    host.error("Could not discard the recovery copy", Errors.describe(ex));
                }
            }
            host.status("Recovery cop" + (targets.size() == 1 ? "y" : "ies") + " discarded");
            return;
        }
        restore(targets.get(0));
    }

    /** Restores one recovery copy into the document. */
    public boolean restore(RecoveryStore.Entry e) {
        Project p;
        try {
            p = store.read(e);
        } catch (IOException | RuntimeException ex) {
            host.error("Could not restore", Errors.describe(ex));
            return false;
        }
        doc.replace(p, e.original(), true); // the autosave writes this session's copy at once
        autosave.flush();
        try {
            store.discard(e);
        } catch (IOException ex) {
            host.status("Restored; the old copy could not be deleted: " + Errors.describe(ex));
        }
        host.showProject(p);
        host.status("Restored " + e.title() + " from the recovery copy — save it to keep it");
        return true;
    }

    // ----- the questions, put through the dialog service -----

    static Answer askUnsaved(Component owner, String name, String action) {
        Object[] options = {"Save", "Don't save", "Cancel"};
        int r = Dialogs.current().choose(owner, "Unsaved changes", "Save the changes to " + name + " before " + action + "?\n"
                + "If you don't save, your changes will be lost.", options, 0, JOptionPane.WARNING_MESSAGE);
        return r == 0 ? Answer.SAVE : r == 1 ? Answer.DONT_SAVE : Answer.CANCEL;
    }

    static RecoveryChoice askRecovery(Component owner, List<RecoveryStore.Entry> entries) {
        JList<String> list = new JList<>(entries.stream().map(RecoveryStore.Entry::describe).toArray(String[]::new));
        list.setSelectionMode(ListSelectionModel.SINGLE_SELECTION);
        list.setSelectedIndex(0);
        list.setVisibleRowCount(Math.min(6, entries.size()));
        Object[] message = {"FaceFit did not exit normally. Unsaved work was kept:", new JScrollPane(list),
                "Restore opens the selected copy; Discard deletes it; Later keeps it for the next start."};
        Object[] options = {"Restore", "Discard", "Later"};
        int r = Dialogs.current().choose(owner, "Recover unsaved work", message, options, 0, JOptionPane.QUESTION_MESSAGE);
        int i = Math.max(0, list.getSelectedIndex());
        if (r == 0) return new RecoveryChoice(RecoveryChoice.Action.RESTORE, entries.get(i));
        if (r == 1) return new RecoveryChoice(RecoveryChoice.Action.DISCARD, entries.get(i));
        return new RecoveryChoice(RecoveryChoice.Action.LATER, null);
    }

    /** JFileChooser for project files. */
    static final class SwingChooser implements Chooser {
        private static JFileChooser chooser(Path folder, String title) {
            JFileChooser fc = new JFileChooser(folder != null ? folder.toFile() : null);
            fc.setDialogTitle(title);
            fc.setFileFilter(new FileNameExtensionFilter("FaceFit projects (.facefit.json, .json)", "json"));
            return fc;
        }

        @Override
        public Path chooseOpen(Component owner, Path folder) {
            JFileChooser fc = chooser(folder, "Open project");
            return fc.showOpenDialog(owner) == JFileChooser.APPROVE_OPTION ? fc.getSelectedFile().toPath() : null;
        }

        @Override
        public Path chooseSave(Component owner, Path folder, String suggested) {
            JFileChooser fc = chooser(folder, "Save project as");
            fc.setSelectedFile(new File(folder != null ? folder.toFile() : new File("."), suggested));
            while (fc.showSaveDialog(owner) == JFileChooser.APPROVE_OPTION) {
                Path p = fc.getSelectedFile().toPath();
                if (!p.toFile().exists()) return p;
                int r = JOptionPane.showConfirmDialog(owner, p.getFileName() + " exists. Replace it?", "Save project as",
                        JOptionPane.YES_NO_OPTION, JOptionPane.WARNING_MESSAGE);
                if (r == JOptionPane.YES_OPTION) return p;
            }
            return null;
        }
    }
}
