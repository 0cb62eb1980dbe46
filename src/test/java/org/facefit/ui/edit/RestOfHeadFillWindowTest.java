package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.io.InputStream;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.image.io.ImageFiles;
import boofcv.struct.image.InterleavedU8;
import org.facefit.image.Rgba;
import org.facefit.ui.MainWindow;
import org.facefit.ui.MainWindowFixture;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The main window's 3D view gets the rendering texture (the photo, filled outside the face) once the mapping runs. */
@Tag("window")
class RestOfHeadFillWindowTest {
    static final long TIMEOUT_S = 60;
    /** The fill changes thousands of pixels on the default portrait (16k filled, 7k bled, computed by the core test). */
    static final int MIN_CHANGED_PIXELS = 1000;

    static MainWindow window;

    @BeforeAll
    static void open() throws Exception {
        window = MainWindowFixture.openMapped(TIMEOUT_S, new Robot());
    }

    @AfterAll
    static void close() throws Exception {
        MainWindowFixture.close(window);
    }

    @Test
    void theViewShowsTheFilledTextureAndTheFaceIsThePhotos() throws Exception {
        InterleavedU8 photo;
        try (InputStream in = EmbeddedData.open(EmbeddedData.PHOTO_PNG)) {
            photo = ImageFiles.read(in, EmbeddedData.PHOTO_PNG);
        }
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(TIMEOUT_S);
        int changed;
        InterleavedU8 shown;
        do {
            BufferedImage img = EditWindowTest.on(() -> window.view().texture());
            shown = ImageFiles.fromBufferedImage(img);
            changed = 0;
            int[] shownPx = Rgba.toArgb(shown), photoPx = Rgba.toArgb(photo);
            for (int i = 0; i < photoPx.length; i++) if (shownPx[i] != photoPx[i]) changed++;
            if (changed >= MIN_CHANGED_PIXELS) break;
            Thread.sleep(100);
        } while (System.nanoTime() < end);
        assertTrue(changed >= MIN_CHANGED_PIXELS, "the view's texture is the filled one: " + changed + " pixels differ from the photo");
        // a pixel in the middle of the face (the nose, texture px ≈ (225, 110) on the portrait) is the photo's
        assertEquals(Rgba.get(photo, 225, 110), Rgba.get(shown, 225, 110));
    }
}
