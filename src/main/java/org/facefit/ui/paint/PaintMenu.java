package org.facefit.ui.paint;

import java.awt.Window;
import java.nio.file.Path;
import java.util.Optional;
import java.util.function.Consumer;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import org.facefit.craft.CraftState;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.job.PaintInputException;
import org.facefit.paint.job.PaintReplay;
import org.facefit.paint.job.SavedPaintings;
import org.facefit.project.Project;
import org.facefit.project.ProjectPainting;
import org.facefit.ui.doc.Dialogs;
import org.facefit.ui.doc.LongTask;
import org.facefit.ui.doc.ProjectDocument;
import org.facefit.ui.doc.ProjectSources;

/**
 * The painting's menu items: "Paint from photo…" ({@link PaintDialog}), "Remove painting" and "Painting stages…"
 * ({@link PaintStepperDialog} on the project's painting, recomputed from its record when it was not made in this
 * session). A painting goes into the project ({@code Project.painting}, saved with it) as one undoable step
 * ({@link PaintedHeadEdit}) and is shown on the face in the main view; a project opened or restored with a painting
 * shows it again.
 */
public final class PaintMenu {
    private final Window owner;
    private final HeadView view;
    private final ProjectDocument document;
    private final Consumer<String> status;
    private PaintDialog dialog;
    private PaintedFaceShown last;
    private ShownPainting shown;
    private LongTask<Replayed> stagesTask;
    private PaintStepperDialog stepper;

    /** The last painting of this session with its record (the stepper needs every intermediate image). */
    private record PaintedFaceShown(org.facefit.paint.job.PaintedFace face, ProjectPainting saved) {
    }

    public PaintMenu(Window owner, HeadView view, ProjectDocument document, Consumer<String> status) {
        this.owner = owner;
        this.view = view;
        this.document = document;
        this.status = status;
        document.addListener((d, change) -> {
            if (change == ProjectDocument.Change.REPLACED) projectReplaced();
        });
    }

    /** Adds the items (after a separator) to {@code menu}; returns this. */
    public PaintMenu install(JMenu menu) {
        JMenuItem paint = new JMenuItem("Paint from photo…");
        paint.setName("paint.menu.paint");
        paint.setToolTipText("Paint the face's texture from an example photo (facial texture analogies, paper 001 §4); saved in the project");
        paint.addActionListener(e -> openDialog());
        JMenuItem remove = new JMenuItem("Remove painting");
        remove.setName("paint.menu.remove");
        remove.setToolTipText("Take the painting out of the project and show the head again (undoable)");
        remove.addActionListener(e -> removePainting());
        JMenuItem stages = new JMenuItem("Painting stages…");
        stages.setName("paint.menu.stages");
        stages.setToolTipText("The painting's stages, step by step (a painting the project brought is painted again first, with its seed)");
        stages.addActionListener(e -> openStages());
        menu.addSeparator();
        menu.add(paint);
        menu.add(remove);
        menu.add(stages);
        return this;
    }

    /** Opens (or brings to front) the Paint from photo dialog. */
    public PaintDialog openDialog() {
        if (dialog == null || !dialog.isDisplayable()) {
            dialog = new PaintDialog(owner, () -> document.project().craft().map(CraftState::positions), this::painted);
        }
        dialog.refreshFaces();
        dialog.setVisible(true);
        dialog.toFront();
        return dialog;
    }

    /**
     * The stepper on the project's painting: at once for the painting made in this session; for one the project brought
     * (opened, restored) after painting it again from the project's record in the background ({@link PaintReplay},
     * deterministic with its seed; progress and Cancel), since the project keeps the inputs, not the stages. Returns the
     * stepper when it opens at once, else null (a message when there is no painting; {@link #stagesTask()} while it is
     * being recomputed).
     */
    public PaintStepperDialog openStages() {
        Optional<ProjectPainting> saved = document.project().painting();
        if (saved.isEmpty()) {
            message("Nothing painted yet: use Paint from photo… first.");
            return null;
        }
        if (last != null && java.util.Arrays.equals(saved.get().png(), last.saved().png())) return showStages(last.face());
        if (stagesTask != null && stagesTask.outcome() == LongTask.Outcome.RUNNING) return null;
        PaintReplay replay;
        try {
            replay = PaintReplay.of(document.project());
        } catch (PaintInputException e) {
            message("The stages of this painting cannot be recomputed: " + e.getMessage());
            return null;
        }
        status.accept("Recomputing the painting's stages from the project (seed " + saved.get().options().get("seed") + ")…");
        stagesTask = LongTask.of(owner, "Recomputing the painting's stages", progress -> replayed(replay, progress))
                .onSuccess(r -> {
                    if (document.project().painting().orElse(null) != replay.saved()) {
                        status.accept("The project's painting changed while its stages were recomputed: open them again");
                        return;
                    }
                    last = new PaintedFaceShown(r.face(), replay.saved());
                    long texels = (long) r.face().texture().width * r.face().texture().height;
                    status.accept(r.differing() == 0 ? "Stages recomputed from the project: the same texture as saved"
                            : String.format(java.util.Locale.ROOT, "Stages recomputed from the project; %d of %d texels differ"
                            + " from the saved painting (its example photo or the painting code changed since)", r.differing(), texels));
                    showStages(r.face());
                })
                .onError(msg -> message("The stages of this painting cannot be recomputed: " + msg))
                .start();
        return null;
    }

    /** A painting painted again, and how many of its texels differ from the saved texture. */
    private record Replayed(org.facefit.paint.job.PaintedFace face, long differing) {
    }

    private static Replayed replayed(PaintReplay replay, LongTask.Progress progress) throws Exception {
        try {
            org.facefit.paint.job.PaintedFace f = replay.paint(new org.facefit.paint.AnalogyMonitor() {
                @Override
                public void progress(long done, long total) {
                    progress.update((double) done / Math.max(1, total), "Painting the face components again…");
                }

                @Override
                public boolean cancelled() {
                    return progress.cancelRequested();
                }
            });
            return new Replayed(f, replay.differingTexels(f));
        } catch (org.facefit.paint.AnalogyCancelledException e) {
            throw new LongTask.Cancelled();
        }
    }

    /** The recomputation of the stages started last, or null. */
    public LongTask<?> stagesTask() { return stagesTask; }

    /** The stepper shown last, or null. */
    public PaintStepperDialog stepper() { return stepper; }

    private PaintStepperDialog showStages(org.facefit.paint.job.PaintedFace face) {
        stepper = new PaintStepperDialog(owner, face);
        stepper.setVisible(true);
        return stepper;
    }

    private void message(String msg) {
        if (!Dialogs.current().error(owner, "Painting stages", msg)) status.accept(msg);
    }

    /** The last painting of this session, or null. */
    public org.facefit.paint.job.PaintedFace last() { return last == null ? null : last.face(); }

    /** Takes the painting out of the project (one undoable step); a message when there is none. */
    public void removePainting() {
        if (document.project().painting().isEmpty()) {
            status.accept("The project has no painting");
            return;
        }
        PaintedHeadEdit edit = new PaintedHeadEdit(view, document.project(), currentShown(), null, "remove painting");
        edit.apply();
        document.postEdit(edit);
        status.accept("Removed the painting; Undo brings it back");
    }

    private void painted(PaintDialog.Result r) {
        Project p = document.project();
        String example = r.example() == null ? Project.EMBEDDED_PORTRAIT : exampleSource(p, r.example());
        ProjectPainting saved = SavedPaintings.of(r.painted(), example, r.face(), r.settings(), r.method());
        ShownPainting after = new ShownPainting(saved, r.painted().mesh(), ImageFiles.toBufferedImage(r.painted().texture()));
        last = new PaintedFaceShown(r.painted(), saved);
        PaintedHeadEdit edit = new PaintedHeadEdit(view, p, currentShown(), after, "paint from photo");
        edit.apply();
        shown = after;
        document.postEdit(edit);
        status.accept("Painted the " + r.face() + " from the photo (" + r.painted().components().size() + " components, kept in the"
                + " project); Undo takes it back, Painting stages… shows how");
    }

    /** The example as the project names sources: relative to the project's folder when it lies inside it. */
    private static String exampleSource(Project p, Path example) {
        return ProjectSources.sourceFor(p, example);
    }

    /** The project's painting as shown (decoded once, reused while the project keeps the same record), or null. */
    private ShownPainting currentShown() {
        Optional<ProjectPainting> saved = document.project().painting();
        if (saved.isEmpty()) return null;
        if (shown != null && shown.saved() == saved.get()) return shown;
        return ShownPainting.of(saved.get());
    }

    /** A project opened, restored or new: its painting is shown on its face, or the head when it has none. */
    private void projectReplaced() {
        shown = null;
        Optional<ProjectPainting> saved = document.project().painting();
        if (saved.isEmpty()) {
            view.showHead();
            return;
        }
        try {
            shown = ShownPainting.of(saved.get());
        } catch (PaintInputException | java.io.UncheckedIOException e) {
            view.showHead();
            String msg = "The project's painting cannot be shown: " + e.getMessage();
            if (!Dialogs.current().error(owner, "Painting", msg)) status.accept(msg);
            return;
        }
        view.showPainted(shown.mesh(), shown.texture());
        status.accept("Showing the project's painting (" + saved.get().face() + ", from " + saved.get().example() + ")");
    }
}
