package org.facefit.paint.job;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.mesh.Mesh;
import org.facefit.paint.AnalogyMonitor;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The stand-in painting on a generated example: ten components, each copying only from its own photo region. */
class EllipseComponentsTest {
    private static PaintExample example;
    private static PaintedFace painted;

    @BeforeAll
    static void paint() {
        example = PaintExample.of("generated", PaintExamples.photo(3));
        painted = FacePaints.standard().paint(example, PaintFace.standard(), PaintExamples.small(5), AnalogyMonitor.NONE);
    }

    @Test
    void tenComponentsEachCopyOnlyFromItsOwnSourceRegion() {
        assertEquals(10, painted.components().size());
        for (PaintedFace.Component c : painted.components()) {
            int[] src = c.analogy().source();
            int used = 0;
            for (int q = 0; q < src.length; q++) {
                if (src[q] < 0) continue;
                used++;
                assertEquals(1, c.sourceMask().data[src[q]], c.name() + ": pixel " + q + " copies from outside its region");
            }
            assertTrue(used > 20, c.name() + " painted only " + used + " pixels");
        }
    }

    @Test
    void theTextureIsOpaqueAndTheMeshKeepsTheReferenceUvs() {
        assertEquals(128, painted.texture().width);
        for (int i = 3; i < painted.texture().data.length; i += 4) assertEquals((byte) 255, painted.texture().data[i]);
        Mesh m = painted.mesh();
        assertArrayEquals(PaintFace.standard().mesh().texCoords(), m.texCoords());
    }

    @Test
    void aFaceOfAnotherTopologyIsOneLine() {
        Mesh tri = Mesh.of(new double[] {0, 0, 0, 1, 0, 0, 0, 1, 0}, new int[] {0, 1, 2});
        PaintInputException e = assertThrows(PaintInputException.class, () -> PaintFace.of("tri.obj", tri));
        assertTrue(e.getMessage().startsWith("tri.obj: 3 vertices, 1 triangles is not the reference face's topology"), e.getMessage());
        assertTrue(!e.getMessage().contains("\n"));
    }

    @Test
    void aPhotoWithoutAFaceIsOneLine() {
        PaintInputException e = assertThrows(PaintInputException.class, () -> PaintExample.of("noise.png", PaintExamples.noFace(1)));
        assertEquals("noise.png: no face found (painting needs a face on the photo)", e.getMessage());
    }
}
