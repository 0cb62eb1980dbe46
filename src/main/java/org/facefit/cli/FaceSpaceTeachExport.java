package org.facefit.cli;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.facefit.files.AtomicFiles;
import org.facefit.teach.StageTable;
import org.facefit.teach.space.FaceSpaceLesson;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.teach.space.FaceSpaceTables;

/**
 * {@code facespace teach --out DIR}: writes every stage of the face-space lesson as
 * {@code teach-space-N-stage.csv} (its table) and {@code teach-space-N-stage.html} (its explanation
 * and equation).
 */
final class FaceSpaceTeachExport {
    private FaceSpaceTeachExport() {
    }

    /** One line per stage: the files written and the table's row count. */
    static List<String> write(FaceSpaceLesson lesson, Path dir) throws IOException {
        List<String> lines = new ArrayList<>();
        for (FaceSpaceStage s : FaceSpaceStage.values()) {
            StageTable t = FaceSpaceTables.of(s, lesson);
            Path csv = dir.resolve(s.fileStem() + ".csv"), html = dir.resolve(s.fileStem() + ".html");
            AtomicFiles.write(csv, t.toCsv().getBytes(StandardCharsets.UTF_8), false);
            AtomicFiles.write(html, s.html().getBytes(StandardCharsets.UTF_8), false);
            lines.add(csv + "  " + html + " (" + t.rows().size() + " rows)");
        }
        return lines;
    }
}
