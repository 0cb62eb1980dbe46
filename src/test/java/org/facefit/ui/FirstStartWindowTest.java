package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.mesh.Mesh;
import org.facefit.settings.Settings;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The first start of a build (an empty start-up cache): the first frame with the head shows the bundled mapping
 * of the default project — its UVs on the head, its rendering texture in the view — never the photo on the
 * head's own UVs.
 */
@Tag("window")
class FirstStartWindowTest {
    private static MainWindow window;
    private static Mesh firstMesh;
    private static double[] firstUv;
    private static BufferedImage firstTexture, photo;
    private static Path cache;

    @BeforeAll
    static void open() throws Exception {
        cache = Files.createTempDirectory("facefit-first-start");
        System.setProperty(Settings.CACHE_DIR, cache.toString());
        window = MainWindowFixture.open(60);
        OnEdt.call(() -> {
            firstMesh = window.view().mesh();
            firstUv = firstMesh.texCoords() == null ? null : firstMesh.texCoords().clone();
            firstTexture = window.view().texture();
            photo = window.photo();
            return null;
        });
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
        System.clearProperty(Settings.CACHE_DIR);
    }

    @Test
    void firstFrameShowsTheBundledMappingNotThePhotoOnRawUvs() {
        StartMapCache.Entry bundled = StartMapCache.bundled(firstMesh.vertexCount()).orElseThrow();
        assertTrue(firstTexture != photo, "the view was given the photo before any mapping of it");
        assertTrue(firstTexture != null, "the bundled mapping was not shown (untextured head)");
        assertArrayEquals(bundled.uv(), firstUv, 0, "the head's UVs at the first frame are not the bundled mapping's");
        assertEquals(bundled.texture().getWidth(), firstTexture.getWidth());
        int differing = 0;
        for (int y = 0; y < firstTexture.getHeight(); y++) {
            for (int x = 0; x < firstTexture.getWidth(); x++) {
                if (firstTexture.getRGB(x, y) != bundled.texture().getRGB(x, y)) differing++;
            }
        }
        assertEquals(0, differing, "texels of the first frame's texture differ from the bundled rendering texture");
    }
}
