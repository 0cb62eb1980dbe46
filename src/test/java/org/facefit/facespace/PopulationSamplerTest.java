package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class PopulationSamplerTest {
    private static final double ALIGNED = 1e-9;
    private static TargetLibrary library;
    private static ReferenceModel reference;

    @BeforeAll
    static void load() throws IOException {
        library = TargetLibrary.embedded();
        reference = ReferenceModel.embedded();
    }

    @Test
    void libraryHasEveryFaceModifier() {
        assertEquals(TargetLibrary.ETHNICITIES.size(), library.femaleMacros().size());
        assertEquals(TargetLibrary.FACE_UNITS.size(), library.faceUnits().size());
        long pairs = library.modifiers().stream().filter(Modifier::isPair).count();
        assertTrue(pairs > 100, pairs + " pair modifiers");
        assertTrue(library.modifiers().stream().noneMatch(m -> TargetLibrary.RIGID.contains(m.name())));
        for (Modifier m : library.modifiers()) assertTrue(m.high().size() > 0, m.name() + " moves the head");
    }

    @Test
    void populationIsSeededVariedAndAligned() {
        PopulationSampler s = new PopulationSampler(library, reference.mesh().positions());
        PopulationSampler.Config c = PopulationSampler.Config.defaults().withCount(6).withSeed(42);
        List<double[]> a = s.sampleAligned(c, reference), b = s.sampleAligned(c, reference);
        assertEquals(6, a.size());
        for (int i = 0; i < a.size(); i++) assertArrayEquals(a.get(i), b.get(i), "same seed, same face " + i);
        assertFalse(Arrays.equals(a.get(0), a.get(1)), "faces differ");
        double[] ref = reference.mesh().positions();
        int[] nose = reference.region(FaceRegion.NOSE);
        for (double[] f : a) {
            for (double x : f) assertTrue(Double.isFinite(x));
            double moved = 0;
            for (int v : nose) moved = Math.max(moved, Math.abs(f[3 * v + 2] - ref[3 * v + 2]));
            assertTrue(moved > 1e-3, "the nose changes");
        }
        assertFalse(Arrays.equals(a.get(0), s.sampleAligned(c.withSeed(43), reference).get(0)), "another seed, another face");
        // the aligned face's centroid over the face regions is the reference's
        double[] f = a.get(3);
        double[] cf = new double[3], cr = new double[3];
        int n = 0;
        for (FaceRegion r : FaceRegion.values()) {
            for (int v : reference.region(r)) {
                for (int k = 0; k < 3; k++) { cf[k] += f[3 * v + k]; cr[k] += ref[3 * v + k]; }
                n++;
            }
        }
        for (int k = 0; k < 3; k++) assertEquals(cr[k] / n, cf[k] / n, ALIGNED);
    }

    @Test
    void badConfigAndTargetsAreRejected() {
        PopulationSampler s = new PopulationSampler(library, reference.mesh().positions());
        assertThrows(IllegalArgumentException.class, () -> s.sample(PopulationSampler.Config.defaults().withCount(0)));
        HeadIndexMap map = HeadIndexMap.embedded();
        IOException e = assertThrows(IOException.class, () -> MorphTarget.read(
                new ByteArrayInputStream("# c\n12 0 0\n".getBytes(StandardCharsets.UTF_8)), "x.target", map));
        assertEquals("x.target: line 2: expected 'index dx dy dz', got '12 0 0'", e.getMessage());
    }
}
