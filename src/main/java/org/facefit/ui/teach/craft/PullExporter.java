package org.facefit.ui.teach.craft;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.facefit.teach.craft.PullStage;
import org.facefit.teach.craft.PullTables;
import org.facefit.ui.stepper.StageExport;

/**
 * Writes a pull stage's picture (PNG) and numbers (CSV) into a folder as {@code teach-pull-N-name.png}
 * and {@code .csv}: the pull stepper's Export buttons. Headless.
 */
final class PullExporter {
    /** Size of exported pictures. */
    static final int WIDTH = 1200, HEIGHT = 720;

    private PullExporter() {
    }

    /** Exports one stage into {@code dir} (created if missing). */
    static StageExport.Written<PullStage> export(PullStage stage, PullPainter painter, Path dir) throws IOException {
        return StageExport.write(stage, painter.render(stage, WIDTH, HEIGHT), PullTables.of(stage, painter.stages()), dir);
    }

    /** Exports every stage into {@code dir}. */
    static List<StageExport.Written<PullStage>> exportAll(PullPainter painter, Path dir) throws IOException {
        return StageExport.writeAll(PullStage.values(), s -> export(s, painter, dir));
    }
}
