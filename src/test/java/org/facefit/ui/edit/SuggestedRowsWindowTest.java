package org.facefit.ui.edit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Dimension;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.JScrollPane;
import javax.swing.SwingUtilities;
import org.facefit.correspond.Correspondence;
import org.facefit.correspond.TexturePoint;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * The points table in a shown window (Xvfb): suggested points read "suggested" with the name in
 * italics, a point moved since its suggestion reads "corrected" in upright type, and the table follows
 * the marks when they change with the points unchanged. Screenshot: target/screenshots/points-table-suggested.png.
 */
@Tag("window")
class SuggestedRowsWindowTest {
    static final int STATE = 5, NAME = 1;
    /** The row whose suggestion is made to differ from where the point is (a corrected point). */
    static final int MOVED_ROW = 3;

    @Test
    void suggestedAndCorrectedRowsAreMarked() throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            EditFixture f = new EditFixture();
            CorrespondenceList list = new CorrespondenceList(f.controller);
            JFrame frame = new JFrame("points");
            frame.add(new JScrollPane(list));
            frame.setSize(new Dimension(700, 300));
            frame.setVisible(true);
            try {
                assertEquals("", list.getValueAt(0, STATE), "nothing suggested yet");
                List<Correspondence> all = f.model.correspondences().all();
                Map<Integer, Correspondence> marks = new HashMap<>();
                for (Correspondence c : all) marks.put(c.id(), c);
                Correspondence moved = all.get(MOVED_ROW);
                marks.put(moved.id(), moved.withTexture(new TexturePoint(moved.texture().x() + 5, moved.texture().y())));
                f.controller.suggestions().restore(marks);
                f.controller.changed();
                for (int r = 0; r < list.getRowCount(); r++) {
                    boolean suggested = r != MOVED_ROW;
                    assertEquals(suggested ? "suggested" : "corrected", list.getValueAt(r, STATE), "row " + r);
                    boolean italic = list.prepareRenderer(list.getCellRenderer(r, NAME), r, NAME).getFont().isItalic();
                    assertEquals(suggested, italic, "row " + r + " name in italics");
                }
                shoot(frame);
                f.controller.suggestions().clear();
                f.controller.changed();
                assertEquals("", list.getValueAt(0, STATE), "cleared marks show in the table");
                assertFalse(list.prepareRenderer(list.getCellRenderer(0, NAME), 0, NAME).getFont().isItalic());
            } finally {
                frame.dispose();
            }
        });
    }

    private static void shoot(JFrame frame) {
        BufferedImage img = new BufferedImage(frame.getContentPane().getWidth(), frame.getContentPane().getHeight(),
                BufferedImage.TYPE_INT_RGB);
        frame.getContentPane().paint(img.getGraphics());
        try {
            Path dir = Files.createDirectories(Path.of("target", "screenshots"));
            assertTrue(ImageIO.write(img, "png", dir.resolve("points-table-suggested.png").toFile()));
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
