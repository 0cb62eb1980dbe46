package org.facefit.paint.job;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import boofcv.struct.image.InterleavedU8;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.facefit.facespace.ReferenceModel;
import org.facefit.image.io.ImageFiles;
import org.facefit.paint.AnalogyMonitor;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.facefit.project.ProjectPainting;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A painting saved in a project (format 5 {@code paint} section, written and read back) and painted again from that
 * record alone gives the same stages: A, A′, B, each component's masks, search (source map) and B′, the blended B′ and
 * the texture, byte for byte — the example a photo file named relative to the project, the face a crafted one.
 */
class PaintReplayTest {
    static final long SEED = 9;
    /** The crafted face: the standard face widened by this factor in x. */
    static final double WIDEN = 1.03;

    @TempDir
    Path dir;

    @Test
    void aSavedPaintingPaintedAgainHasTheSameStages() throws Exception {
        Path photo = dir.resolve("example.png");
        ImageFiles.writePng(PaintExamples.photo(SEED), photo);
        double[] positions = ReferenceModel.embedded().mesh().positions().clone();
        for (int i = 0; i < positions.length; i += 3) positions[i] *= WIDEN;
        PaintSettings s = PaintExamples.small(SEED);
        FacePaint painter = FacePaints.standard();
        PaintedFace first = painter.paint(PaintExample.read(photo), PaintFace.crafted(positions), s, AnalogyMonitor.NONE);
        Project p = Project.defaultProject();
        p.setPainting(SavedPaintings.of(first, "example.png", "crafted face", s, painter.describe()));
        Path file = dir.resolve("painted.facefit.json");
        ProjectIO.write(p, file);

        PaintReplay replay = PaintReplay.of(ProjectIO.read(file));
        PaintedFace again = replay.paint(AnalogyMonitor.NONE);
        assertEquals(0, replay.differingTexels(again), "texels of the repeat differ from the saved texture");
        same(first.texture(), again.texture(), "texture");
        same(first.a(), again.a(), "A");
        same(first.aPrime(), again.aPrime(), "A′");
        same(first.b(), again.b(), "B");
        same(first.bPrime(), again.bPrime(), "B′");
        assertEquals(first.components().size(), again.components().size());
        for (int k = 0; k < first.components().size(); k++) {
            PaintedFace.Component c0 = first.components().get(k), c1 = again.components().get(k);
            assertEquals(c0.name(), c1.name());
            assertArrayEquals(c0.sourceMask().data, c1.sourceMask().data, c0.name() + ": source mask");
            assertArrayEquals(c0.targetMask().data, c1.targetMask().data, c0.name() + ": target mask");
            assertArrayEquals(c0.analogy().source(), c1.analogy().source(), c0.name() + ": the search (source map)");
            same(c0.analogy().image(), c1.analogy().image(), c0.name() + ": B′");
        }
    }

    @Test
    void aRecordWithoutItsInputsSaysWhichIsMissing() {
        Project p = Project.defaultProject();
        ProjectPainting full = painting(SavedPaintings.options(PaintSettings.defaults()), new FacePainterPaint().describe());
        Map<String, Object> noSeed = new LinkedHashMap<>(full.options());
        noSeed.remove("seed");
        p.setPainting(painting(noSeed, full.method()));
        PaintInputException e = assertThrows(PaintInputException.class, () -> PaintReplay.of(p));
        assertTrue(e.getMessage().contains("seed"), e.getMessage());
        p.setPainting(painting(full.options(), "a method of another version"));
        e = assertThrows(PaintInputException.class, () -> PaintReplay.of(p));
        assertTrue(e.getMessage().contains("a method of another version"), e.getMessage());
        p.setPainting(full);
        assertEquals(full, PaintReplay.of(p).saved());
    }

    /** A record with the standard face, its own UVs and an 8 × 8 black texture. */
    static ProjectPainting painting(Map<String, Object> options, String method) {
        var ref = ReferenceModel.embedded().mesh();
        InterleavedU8 one = new InterleavedU8(8, 8, 4);
        for (int i = 3; i < one.data.length; i += 4) one.data[i] = (byte) 255;
        try {
            return new ProjectPainting(Project.EMBEDDED_PORTRAIT, "standard face", method, options, ref.positions().clone(),
                    ref.texCoords().clone(), ref.triangleTexCoords().clone(), ImageFiles.pngBytes(one));
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    static void same(InterleavedU8 a, InterleavedU8 b, String what) {
        assertEquals(a.width, b.width, what);
        assertEquals(a.height, b.height, what);
        assertArrayEquals(a.data, b.data, what);
    }
}
