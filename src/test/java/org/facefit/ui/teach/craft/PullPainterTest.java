package org.facefit.ui.teach.craft;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.IntStream;
import javax.imageio.ImageIO;
import org.facefit.anthropometry.AnthropometryTable;
import org.facefit.anthropometry.SourceSet;
import org.facefit.craft.CraftOptions;
import org.facefit.craft.CraftSession;
import org.facefit.craft.PullHandle;
import org.facefit.craft.PullStages;
import org.facefit.facespace.ContourCurve;
import org.facefit.facespace.FaceRegion;
import org.facefit.facespace.FaceSpaces;
import org.facefit.facespace.ReferenceModel;
import org.facefit.teach.craft.PullStage;
import org.junit.jupiter.api.Test;

/**
 * The pull stepper's pictures, headless: a lower-lip pull drawn at every stage; the pictures differ
 * from stage to stage, the face covers a good share of each, and the peeling-weight dot of the
 * grabbed point (weight 1: the scale's red) is drawn in the SOI stage. Written to target/screenshots/
 * (pull-stage-N.png) to look at.
 */
class PullPainterTest {
    static final int W = 1200, H = 720;
    /** The face must cover at least this share of the picture (the rest is background). */
    static final double MIN_FACE_SHARE = 0.25;

    @Test
    void everyStageIsDrawnAndDiffersFromTheOneBefore() throws Exception {
        ReferenceModel ref = ReferenceModel.embedded();
        CraftSession s = new CraftSession(ref, FaceSpaces.defaultSpace(),
                AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F"), CraftOptions.defaults());
        int[] chain = s.face().curve(ContourCurve.LOWER_LIP);
        int i = chain.length / 2;
        PullStages st = s.stagesOf(s.positions(), PullHandle.curvePoint(ContourCurve.LOWER_LIP, i, chain[i]), new double[] {0, -0.03, 0.01},
                4);
        int[] frame = Arrays.stream(FaceRegion.values()).flatMapToInt(r -> IntStream.of(ref.region(r))).distinct().sorted().toArray();
        PullPainter p = new PullPainter(st, s.mesh().triangles(), frame);
        Path shots = Path.of("target", "screenshots");
        Files.createDirectories(shots);
        int[] previous = null;
        for (PullStage stage : PullStage.values()) {
            BufferedImage img = p.render(stage, W, H);
            ImageIO.write(img, "png", shots.resolve("pull-stage-" + stage.number() + ".png").toFile());
            int[] px = img.getRGB(0, 0, W, H, null, 0, W);
            long face = Arrays.stream(px).filter(c -> c != PullPainter.BG.getRGB()).count();
            assertTrue(face > MIN_FACE_SHARE * W * H, stage + ": the face covers " + face + " pixels");
            if (previous != null) assertNotEquals(Arrays.hashCode(previous), Arrays.hashCode(px), stage + " looks like the stage before");
            previous = px;
        }
        BufferedImage soi = p.render(PullStage.SOI, W, H);
        int red = Heat.colour(1).getRGB();
        long reds = IntStream.of(soi.getRGB(0, 0, W, H, null, 0, W)).filter(c -> c == red).count();
        assertTrue(reds > 0, "the grabbed point's weight-1 dot is drawn");
        assertEquals(1.0, st.peel()[indexOf(st.constrained(), chain[i])], 1e-12, "the grabbed point has peeling weight 1");
    }

    private static int indexOf(int[] a, int v) {
        for (int k = 0; k < a.length; k++) if (a[k] == v) return k;
        return -1;
    }
}
