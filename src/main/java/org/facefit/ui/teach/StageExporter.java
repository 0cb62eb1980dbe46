package org.facefit.ui.teach;

import org.facefit.image.io.ImageFiles;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;


import org.facefit.teach.Stage;
import org.facefit.teach.StageFile;
import org.facefit.teach.StageTable;
import org.facefit.teach.TeachData;
import org.facefit.ui.stepper.StageExport;

/**
 * Writes a stage's picture (PNG) and numbers (CSV) to a directory: {@code teach-N-name.png} and
 * {@code teach-N-name.csv}. Headless (Java2D only), used by the stepper's Export button, the
 * {@code teach} subcommand and the tests.
 */
public final class StageExporter {
    /** Size of exported pictures. */
    public static final int WIDTH = 1200, HEIGHT = 720;

    private StageExporter() { }

    /** Exports one stage into {@code dir} (created if missing). */
    public static StageFile export(Stage stage, TeachData data, Path dir) throws IOException {
        return export(stage, data, new StagePainter(data), dir);
    }

    /** Exports every stage into {@code dir}. */
    public static List<StageFile> exportAll(TeachData data, Path dir) throws IOException {
        StagePainter painter = new StagePainter(data);
        List<StageFile> out = new ArrayList<>();
        for (Stage s : Stage.values()) out.add(export(s, data, painter, dir));
        return out;
    }

    static StageFile export(Stage stage, TeachData data, StagePainter painter, Path dir) throws IOException {
        StageExport.Written<Stage> w = StageExport.write(stage, painter.render(stage, WIDTH, HEIGHT), StageTable.of(stage, data), dir);
        return new StageFile(stage, w.png(), w.csv(), w.rows());
    }

    /** Writes a PNG atomically (temporary file, fsync, rename). */
    public static void writePng(BufferedImage img, Path file) throws IOException {
        ImageFiles.writePng(ImageFiles.fromBufferedImage(img), file);
    }
}
