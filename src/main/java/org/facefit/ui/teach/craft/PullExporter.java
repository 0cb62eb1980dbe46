package org.facefit.ui.teach.craft;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import org.facefit.teach.StageTable;
import org.facefit.teach.craft.PullStage;
import org.facefit.teach.craft.PullTables;

/**
 * Writes a pull stage's picture (PNG) and numbers (CSV) into a folder as {@code teach-pull-N-name.png}
 * and {@code .csv}: the pull stepper's Export buttons. Headless.
 */
final class PullExporter {
    /** Size of exported pictures. */
    static final int WIDTH = 1200, HEIGHT = 720;

    /** What one export wrote. */
    record Written(PullStage stage, Path png, Path csv, int rows) {
    }

    private PullExporter() {
    }

    /** Exports one stage into {@code dir} (created if missing). */
    static Written export(PullStage stage, PullPainter painter, Path dir) throws IOException {
        Files.createDirectories(dir);
        Path png = dir.resolve(stage.fileStem() + ".png"), csv = dir.resolve(stage.fileStem() + ".csv");
        BufferedImage img = painter.render(stage, WIDTH, HEIGHT);
        ImageFiles.writePng(ImageFiles.fromBufferedImage(img), png);
        StageTable t = PullTables.of(stage, painter.stages());
        AtomicFiles.write(csv, t.toCsv().getBytes(StandardCharsets.UTF_8), true);
        return new Written(stage, png, csv, t.rows().size());
    }

    /** Exports every stage into {@code dir}. */
    static List<Written> exportAll(PullPainter painter, Path dir) throws IOException {
        List<Written> out = new ArrayList<>();
        for (PullStage s : PullStage.values()) out.add(export(s, painter, dir));
        return out;
    }
}
