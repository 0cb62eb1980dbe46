package org.facefit.teach.paint;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.paint.job.FacePaints;
import org.facefit.paint.job.PaintExample;
import org.facefit.paint.job.PaintExamples;
import org.facefit.paint.job.PaintFace;
import org.facefit.paint.job.PaintedFace;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The painting's stages: five per component and the texture, exported as PNGs of one size. */
class PaintStagePicturesTest {
    private static PaintedFace painted;

    @TempDir
    Path dir;

    @BeforeAll
    static void paint() {
        PaintExample ex = PaintExample.of("generated", PaintExamples.photo(3));
        painted = FacePaints.standard().paint(ex, PaintFace.standard(), PaintExamples.small(5), AnalogyMonitor.NONE);
    }

    @Test
    void fiftyOneStagesForTenComponents() throws IOException {
        assertEquals(51, PaintStagePictures.count(10));
        List<Path> files = PaintStagePictures.exportAll(painted, dir);
        assertEquals(PaintStagePictures.count(painted.components().size()), files.size());
        assertEquals("teach-paint-1-a-left-eye.png", files.get(0).getFileName().toString());
        assertEquals("teach-paint-4-search-left-eye.png", files.get(30).getFileName().toString());
        assertEquals("teach-paint-6-texture.png", files.get(50).getFileName().toString());
        for (Path f : files) {
            InterleavedU8 img = ImageFiles.read(f);
            assertEquals(2 * PaintStagePictures.PANEL, img.width, f.toString());
            assertEquals(PaintStagePictures.PANEL + PaintStagePictures.STRIP, img.height, f.toString());
        }
        assertTrue(Files.size(files.get(0)) > 1000);
    }

    @Test
    void theSourceMapColoursTheCopiedPositions() {
        PaintedFace.Component c = painted.components().get(0);
        InterleavedU8 map = PaintStagePictures.sourceMap(c, painted.aPrime().width);
        int[] box = PaintStagePictures.box(c.sourceMask());
        int[] src = c.analogy().source();
        int shown = 0;
        for (int q = 0; q < src.length; q++) {
            int v = org.facefit.image.Rgba.get(map, q % map.width, q / map.width) & 0xFFFFFF;
            if (src[q] < 0) assertEquals(0, v);
            else {
                int x = src[q] % painted.aPrime().width;
                assertEquals(255 * (x - box[0]) / (box[2] - box[0]), v >> 16, "red is the copied column within the region");
                shown++;
            }
        }
        assertNotEquals(0, shown);
    }
}
