package org.facefit.ui.teach.space;

import org.facefit.files.AtomicFiles;
import org.facefit.image.io.ImageFiles;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;


import org.facefit.teach.StageTable;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.teach.space.FaceSpaceTables;

/**
 * Writes a face-space stage's picture (PNG) and numbers (CSV) into a folder as
 * {@code teach-space-N-name.png} and {@code .csv}: the lesson window's Export buttons. Headless.
 */
final class SpaceExporter {
    /** Size of exported pictures. */
    static final int WIDTH = 1200, HEIGHT = 720;

    /** What one export wrote. */
    record Written(FaceSpaceStage stage, Path png, Path csv, int rows) { }

    private SpaceExporter() { }

    /** Exports one stage into {@code dir} (created if missing), the picture drawn as the painter's state shows it. */
    static Written export(FaceSpaceStage stage, SpacePainter painter, Path dir) throws IOException {
        Files.createDirectories(dir);
        Path png = dir.resolve(stage.fileStem() + ".png"), csv = dir.resolve(stage.fileStem() + ".csv");
        BufferedImage img = painter.render(stage, WIDTH, HEIGHT);
        ImageFiles.writePng(ImageFiles.fromBufferedImage(img), png);
        StageTable t = FaceSpaceTables.of(stage, painter.lesson());
        AtomicFiles.write(csv, t.toCsv().getBytes(StandardCharsets.UTF_8), true);
        return new Written(stage, png, csv, t.rows().size());
    }

    /** Exports every stage into {@code dir}. */
    static List<Written> exportAll(SpacePainter painter, Path dir) throws IOException {
        List<Written> out = new ArrayList<>();
        for (FaceSpaceStage s : FaceSpaceStage.values()) out.add(export(s, painter, dir));
        return out;
    }
}
