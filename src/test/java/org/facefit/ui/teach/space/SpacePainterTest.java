package org.facefit.ui.teach.space;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import javax.imageio.ImageIO;

import org.facefit.facespace.TargetLibrary;
import org.facefit.settings.Settings;
import org.facefit.teach.space.FaceSpaceLesson;
import org.facefit.teach.space.FaceSpaceStage;
import org.facefit.teach.space.FaceSpaceTables;
import org.facefit.ui.stepper.StageExport;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The lesson's pictures drawn headless on the default face space: every stage is drawn (not blank),
 * a mode slider changes the mean-and-modes picture and back at the mean it is the same again, and
 * Export writes each stage's PNG and CSV.
 */
class SpacePainterTest {
    /** A stage picture has at least this many colours (shaded faces, not a blank page). */
    static final int MIN_COLOURS = 150;
    /** Mean per-pixel change (0..765) that counts as "the face changed". */
    static final double MIN_MEAN_CHANGE = 1.0;
    static final Path CACHE = Path.of("target", "test-facespace-cache");

    static FaceSpaceLesson lesson;

    @BeforeAll
    static void load() throws Exception {
        System.setProperty(Settings.CACHE_DIR, CACHE.toAbsolutePath().toString());
        lesson = FaceSpaceLesson.defaults(TargetLibrary.embedded());
    }

    @AfterAll
    static void clear() {
        System.clearProperty(Settings.CACHE_DIR);
    }

    static SpacePainter painter() {
        return new SpacePainter(lesson, new ModeSliders(lesson.space(), ModeSliders.DEFAULT_COUNT));
    }

    @Test
    void everyStageIsDrawn() {
        SpacePainter p = painter();
        for (FaceSpaceStage s : FaceSpaceStage.values()) {
            BufferedImage img = p.render(s, 900, 560);
            assertTrue(colours(img) >= MIN_COLOURS, s + " has only " + colours(img) + " colours");
        }
    }

    @Test
    void aModeSliderReshapesTheFaceAndTheMeanComesBack() {
        SpacePainter p = painter();
        BufferedImage mean = p.render(FaceSpaceStage.MODES, 900, 560);
        p.sliders().set(0, ModeSliders.LIMIT);
        BufferedImage moved = p.render(FaceSpaceStage.MODES, 900, 560);
        double change = meanChange(mean, moved);
        assertTrue(change >= MIN_MEAN_CHANGE, "+3 SD of mode 1 changed the picture by only " + change);
        p.sliders().reset();
        assertEquals(0, meanChange(mean, p.render(FaceSpaceStage.MODES, 900, 560)));
    }

    @Test
    void exportWritesEachStagesPictureAndTable() throws Exception {
        Path dir = Path.of("target", "screenshots", "facespace-export");
        List<StageExport.Written<FaceSpaceStage>> w = SpaceExporter.exportAll(painter(), dir);
        assertEquals(FaceSpaceStage.values().length, w.size());
        for (StageExport.Written<FaceSpaceStage> f : w) {
            BufferedImage img = ImageIO.read(f.png().toFile());
            assertEquals(SpaceExporter.WIDTH, img.getWidth());
            assertEquals(SpaceExporter.HEIGHT, img.getHeight());
            assertEquals(FaceSpaceTables.of(f.stage(), lesson).rows().size(), f.rows());
            assertEquals(f.rows() + 1, Files.readAllLines(f.csv()).size(), f.csv() + ": header and one line per row");
        }
    }

    static int colours(BufferedImage img) {
        Set<Integer> s = new HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 2) for (int x = 0; x < img.getWidth(); x += 2) s.add(img.getRGB(x, y));
        return s.size();
    }

    static double meanChange(BufferedImage a, BufferedImage b) {
        assertEquals(a.getWidth(), b.getWidth());
        assertEquals(a.getHeight(), b.getHeight());
        long sum = 0;
        for (int y = 0; y < a.getHeight(); y++) {
            for (int x = 0; x < a.getWidth(); x++) {
                int p = a.getRGB(x, y), q = b.getRGB(x, y);
                sum += Math.abs(((p >> 16) & 255) - ((q >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((q >> 8) & 255))
                        + Math.abs((p & 255) - (q & 255));
            }
        }
        return sum / (double) (a.getWidth() * a.getHeight());
    }
}
