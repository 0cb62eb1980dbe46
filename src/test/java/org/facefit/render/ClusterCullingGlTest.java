package org.facefit.render;

import org.facefit.mesh.Bounds;
import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Cluster culling ({@link SurfaceClusters}) changes which triangles are submitted, never the picture:
 * the embedded head (open at the neck, eyes and mouth) drawn with and without culling from views that
 * look into its openings, from behind, and zoomed on the mouth must give the same pixels. Both draws use
 * the same (cluster-ordered) index buffer, so the only possible difference is a culled triangle that
 * should have shown. On failure both images and a diff go to target/cluster-failures/.
 */
@Tag("gl")
class ClusterCullingGlTest {
    static final int WIDTH = 240, HEIGHT = 224;
    /** A channel may differ by this much (0..255): none expected, one level of rounding allowed. */
    static final int CHANNEL_TOLERANCE = 1;
    /** Pixels allowed to differ by more than {@link #CHANNEL_TOLERANCE}: none — a missing cluster shows as a patch. */
    static final int MAX_DIFFERING_PIXELS = 0;

    private static OffscreenRenderer r;
    private static Mesh head;

    @BeforeAll
    static void open() {
        r = new OffscreenRenderer(0);
        head = Subdivision.loop(EmbeddedData.genericHead(), 1);
        r.scene().setMesh(head);
        r.scene().setMode(SceneRenderer.Mode.SHADED);
    }

    @AfterAll
    static void close() {
        if (r != null) r.close();
    }

    /** Cameras: name, yaw and pitch in degrees (yaw 0 = from the front, 90 = from the character's left), distance as a multiple of the fitted one, target (centre, mouth, eye). */
    @ParameterizedTest
    @ValueSource(strings = {"front:0:0:1:centre", "back:180:0:1:centre", "below-into-neck:0:-70:1:centre", "behind-below:160:-45:1:centre",
            "into-left-eye:15:5:0.15:eye", "into-left-eye-from-above:-20:40:0.2:eye", "mouth-zoom:0:0:0.3:mouth",
            "mouth-zoom-side:35:-10:0.3:mouth", "side:90:0:1:centre"})
    void culledDrawEqualsFullDraw(String spec) throws Exception {
        String[] s = spec.split(":");
        Camera cam = camera(Double.parseDouble(s[1]), Double.parseDouble(s[2]), Double.parseDouble(s[3]), s[4]);
        SceneRenderer scene = r.scene();
        scene.setClusterCulling(false);
        InterleavedU8 full = r.render(cam, WIDTH, HEIGHT);
        int all = scene.drawnTriangles();
        scene.setClusterCulling(true);
        InterleavedU8 culled = r.render(cam, WIDTH, HEIGHT);
        int drawn = scene.drawnTriangles();
        assertEquals(head.triangleCount(), all, "unculled draw submits every triangle");
        assertTrue(drawn <= all, "culling submits at most every triangle");
        Path views = Path.of("target", "cluster-views");
        Files.createDirectories(views);
        ImageFiles.writePng(culled, views.resolve(s[0] + "-" + drawn + "-of-" + all + ".png"));
        assertSame(s[0], full, culled);
        if (s[0].equals("back") || s[0].startsWith("mouth-zoom")) {
            assertTrue(drawn < all, s[0] + ": something is culled (" + drawn + " of " + all + " drawn)");
        }
    }

    static Camera camera(double yaw, double pitch, double distanceFactor, String target) {
        Bounds b = Bounds.of(head);
        Camera c = new Camera().fit(b).angles(Math.toRadians(yaw), Math.toRadians(pitch));
        double w = b.maxX() - b.minX(), h = b.maxY() - b.minY(), d = b.maxZ() - b.minZ();
        switch (target) {
            // The mouth lies low on the front of the face; the character's left eye opening at +x, mid-height.
            case "mouth" -> c.target(b.centreX(), b.minY() + 0.30 * h, b.maxZ() - 0.10 * d);
            case "eye" -> c.target(b.centreX() + 0.18 * w, b.minY() + 0.50 * h, b.maxZ() - 0.17 * d);
            default -> { }
        }
        return c.distance(c.distance() * distanceFactor);
    }

    static void assertSame(String name, InterleavedU8 expected, InterleavedU8 actual) throws Exception {
        int n = expected.width * expected.height;
        int[] a = Rgba.toArgb(actual), e = Rgba.toArgb(expected);
        int[] diff = new int[n];
        int differing = 0, worst = 0;
        for (int i = 0; i < n; i++) {
            int d = Math.max(Math.abs(((a[i] >> 16) & 255) - ((e[i] >> 16) & 255)),
                    Math.max(Math.abs(((a[i] >> 8) & 255) - ((e[i] >> 8) & 255)), Math.abs((a[i] & 255) - (e[i] & 255))));
            worst = Math.max(worst, d);
            if (d > CHANNEL_TOLERANCE) {
                differing++;
                diff[i] = 0xFFFF0000;
            } else {
                diff[i] = 0xFF000000 | (((e[i] >> 8) & 255) / 4 * 0x010101);
            }
        }
        if (differing > MAX_DIFFERING_PIXELS) {
            Path dir = Path.of("target", "cluster-failures");
            Files.createDirectories(dir);
            ImageFiles.writePng(expected, dir.resolve(name + "-unculled.png"));
            ImageFiles.writePng(actual, dir.resolve(name + "-culled.png"));
            ImageFiles.writePng(Rgba.fromArgb(expected.width, expected.height, diff), dir.resolve(name + "-diff.png"));
            fail(name + ": " + differing + " pixels differ by more than " + CHANNEL_TOLERANCE + " (worst " + worst + "); images in " + dir.toAbsolutePath());
        }
    }
}
