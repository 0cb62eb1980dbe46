package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.facespace.FaceRegion;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code facespace info FS --out DIR}: the variance plot, the mode sheets and the mean's anthropometry. */
@Tag("gl")
class FaceSpaceInfoImagesGlTest {
    @TempDir
    Path dir;

    @Test
    void writesPlotRendersAndAnthropometry() throws IOException {
        Path fs = dir.resolve("small.fs");
        InfoCommandTest.Run b = InfoCommandTest.run("facespace", "build", "--makehuman", "--count", "8", "--out", fs.toString());
        assertEquals(0, b.code(), b.err());
        Path out = dir.resolve("info");
        InfoCommandTest.Run r = InfoCommandTest.run("facespace", "info", fs.toString(), "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        for (String f : new String[] {"variance.png", "modes-global.png", "modes-regions.png", "mean-anthropometry.txt",
                "mean-anthropometry.json"}) {
            assertTrue(r.out().contains("wrote " + out.resolve(f)), r.out());
        }
        InterleavedU8 plot = ImageFiles.read(out.resolve("variance.png"));
        assertEquals(3 * 400, plot.width);
        assertEquals(3 * 240, plot.height);
        InterleavedU8 global = ImageFiles.read(out.resolve("modes-global.png"));
        assertEquals(6 * FaceSpaceImages.CELL, global.width);
        assertEquals(3 * FaceSpaceImages.CELL, global.height);
        int c = FaceSpaceImages.CELL / 2;
        // the head is drawn in every cell: the centre differs from the background of the cell's corner
        for (int col = 0; col < 6; col++) {
            assertNotEquals(Rgba.get(global, col * FaceSpaceImages.CELL + c, c), Rgba.get(global, col * FaceSpaceImages.CELL + 3,
                    FaceSpaceImages.CELL - 3), "cell " + col);
        }
        InterleavedU8 regions = ImageFiles.read(out.resolve("modes-regions.png"));
        assertEquals(FaceRegion.values().length * FaceSpaceImages.CELL, regions.height);
        // -3 SD and +3 SD of global mode 1 differ from the mean
        assertTrue(differs(global, 0, 2), "mode 1 -3 SD looks like the mean");
        assertTrue(differs(global, 4, 2), "mode 1 +3 SD looks like the mean");
        JsonNode json = new ObjectMapper().readTree(out.resolve("mean-anthropometry.json").toFile());
        assertEquals(20, json.get("measurements").size());
        assertTrue(Files.readString(out.resolve("mean-anthropometry.txt")).contains("ex-ex (mm)"));
    }

    private static boolean differs(InterleavedU8 img, int colA, int colB) {
        int n = FaceSpaceImages.CELL, diff = 0;
        for (int y = 30; y < n; y++) {
            for (int x = 0; x < n; x++) if (Rgba.get(img, colA * n + x, y) != Rgba.get(img, colB * n + x, y)) diff++;
        }
        return diff > n * n / 50;
    }
}
