package org.facefit.ui.teach.space;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.teach.space.FaceSpaceTables;
import org.facefit.ui.stepper.StageExport;

/**
 * Writes a face-space stage's picture (PNG) and numbers (CSV) into a folder as
 * {@code teach-space-N-name.png} and {@code .csv}: the lesson window's Export buttons. Headless.
 */
final class SpaceExporter {
    /** Size of exported pictures. */
    static final int WIDTH = 1200, HEIGHT = 720;

    private SpaceExporter() { }

    /** Exports one stage into {@code dir} (created if missing), the picture drawn as the painter's state shows it. */
    static StageExport.Written<FaceSpaceStage> export(FaceSpaceStage stage, SpacePainter painter, Path dir) throws IOException {
        return StageExport.write(stage, painter.render(stage, WIDTH, HEIGHT), FaceSpaceTables.of(stage, painter.lesson()), dir);
    }

    /** Exports every stage into {@code dir}. */
    static List<StageExport.Written<FaceSpaceStage>> exportAll(SpacePainter painter, Path dir) throws IOException {
        return StageExport.writeAll(FaceSpaceStage.values(), s -> export(s, painter, dir));
    }
}
