package org.facefit.ui.stepper;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JFileChooser;
import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.teach.LessonStage;
import org.facefit.teach.StageTable;

/**
 * The steppers' Export: a folder chosen by the user, then a stage's picture as {@code STEM.png} and its
 * numbers as {@code STEM.csv} ({@link LessonStage#fileStem()}), both written atomically.
 */
public final class StageExport {
    /** What one export wrote: the files and the table's data rows (under its header). */
    public record Written<S extends LessonStage>(S stage, Path png, Path csv, int rows) {
    }

    private StageExport() {
    }

    /** Writes {@code picture} and {@code table} of {@code stage} into {@code dir} (created if missing). */
    public static <S extends LessonStage> Written<S> write(S stage, BufferedImage picture, StageTable table, Path dir)
            throws IOException {
        Files.createDirectories(dir);
        Path png = dir.resolve(stage.fileStem() + ".png"), csv = dir.resolve(stage.fileStem() + ".csv");
        ImageFiles.writePng(ImageFiles.fromBufferedImage(picture), png);
        AtomicFiles.write(csv, table.toCsv().getBytes(StandardCharsets.UTF_8), true);
        return new Written<>(stage, png, csv, table.rows().size());
    }

    /** One stage's export, for {@link #writeAll}. */
    public interface One<S extends LessonStage> {
        Written<S> export(S stage) throws IOException;
    }

    /** Exports every stage in order. */
    public static <S extends LessonStage> List<Written<S>> writeAll(S[] stages, One<S> one) throws IOException {
        List<Written<S>> out = new ArrayList<>();
        for (S s : stages) out.add(one.export(s));
        return out;
    }

    /**
     * Asks for the folder to export into, for every stage ({@code all}) or for {@code shown}; null when the
     * user cancels.
     */
    public static Path chooseFolder(Component parent, LessonStage shown, boolean all) {
        JFileChooser fc = new JFileChooser();
        fc.setDialogTitle(all ? "Export all stages to folder" : "Export " + shown.fileStem() + ".png/.csv to folder");
        fc.setFileSelectionMode(JFileChooser.DIRECTORIES_ONLY);
        if (fc.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) return null;
        return fc.getSelectedFile().toPath();
    }
}
