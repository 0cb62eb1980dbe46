package org.facefit.ui.scan;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.TreeSet;
import java.util.concurrent.TimeUnit;
import javax.imageio.ImageIO;
import org.facefit.scanner.ScannerClient;
import org.facefit.ui.doc.Dialogs;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The Scan dialog under Xvfb on a socat pty pair with the simulator: a small scan fills the live
 * preview column by column; the screen shows it. Screenshot: target/screenshots/scan-dialog.png
 * (docs/images/scan-dialog.png is a copy from a 360 × 200 run: -Dfacefit.test.scanSteps=360 -Dfacefit.test.scanRows=200).
 */
@Tag("window")
class ScanDialogWindowTest {
    static final int STEPS = Integer.getInteger("facefit.test.scanSteps", 36);
    static final int ROWS = Integer.getInteger("facefit.test.scanRows", 32);
    static final int STEP_MS = Integer.getInteger("facefit.test.stepMs", 30);
    static final long WAIT_S = 20;
    /** Share of the on-screen texture preview that must differ from the not-yet-received grey. */
    static final double MIN_FILLED_SHARE = 0.9;
    /** Per-channel distance from {@link ScanPreview#EMPTY} below which a screen pixel counts as empty. */
    static final int TOL_EMPTY = 6;

    @TempDir
    Path dir;

    @Test
    void smallScanFillsTheLivePreview() throws Exception {
        Dialogs.use(Dialogs.headless());
        if (Boolean.getBoolean("facefit.test.flatlaf")) EventQueue.invokeAndWait(com.formdev.flatlaf.FlatLightLaf::setup);
        Path folder = dir.resolve("scan");
        try (Pty pty = new Pty().simulator(Pty.subject(), STEP_MS)) {
            ScanDialog[] d = new ScanDialog[1];
            EventQueue.invokeAndWait(() -> {
                d[0] = new ScanDialog(null);
                d[0].setConfig(new ScannerClient.Config(400, 2000, 1500, 3));
                d[0].connection().setPortName(pty.host.toString());
                d[0].setFolder(folder);
                d[0].setScanSize(STEPS, ROWS);
                d[0].setSize(980, 720);
                d[0].setVisible(true);
                d[0].start(false);
            });
            ScanDialog dialog = d[0];
            try {
                TreeSet<Integer> seen = new TreeSet<>();
                boolean midway = false;
                Files.createDirectories(Path.of("target", "screenshots"));
                long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(WAIT_S);
                while (System.nanoTime() < until) {
                    ScanController c = dialog.controller();
                    if (c.preview() != null) {
                        int n = c.preview().filledCount();
                        seen.add(n);
                        if (!midway && n >= STEPS / 2 && n < STEPS) {
                            midway = true;
                            ImageIO.write(capture(dialog), "png", Path.of("target", "screenshots", "scan-dialog-midway.png").toFile());
                        }
                    }
                    if (c.awaitEnd(20, TimeUnit.MILLISECONDS)) break;
                }
                ScanController c = dialog.controller();
                assertEquals(ScanController.Outcome.COMPLETE, c.outcome(), c.message());
                assertEquals(STEPS, c.preview().filledCount());
                assertTrue(seen.stream().anyMatch(n -> n > 0 && n < STEPS), "the preview grew step by step: " + seen);
                Thread.sleep(400); // the last repaint
                BufferedImage shot = capture(dialog);
                ImageIO.write(shot, "png", Path.of("target", "screenshots", "scan-dialog.png").toFile());
                double filled = filledShare(dialog);
                assertTrue(filled >= MIN_FILLED_SHARE, "on-screen texture preview filled: " + filled);
                String[] status = new String[1];
                EventQueue.invokeAndWait(() -> status[0] = dialog.statusText());
                assertTrue(status[0].startsWith("✓"), status[0]);
                assertTrue(Files.exists(folder.resolve("texture.png")));
            } finally {
                EventQueue.invokeAndWait(dialog::dispose);
            }
        }
    }

    static BufferedImage capture(ScanDialog d) throws Exception {
        Rectangle[] r = new Rectangle[1];
        EventQueue.invokeAndWait(() -> r[0] = d.getBounds());
        return new Robot().createScreenCapture(r[0]);
    }

    /** The share of the texture panel's image area (centre 80 %) on screen that is not the empty grey. */
    static double filledShare(ScanDialog d) throws Exception {
        Rectangle[] r = new Rectangle[1];
        EventQueue.invokeAndWait(() -> {
            ImagePanel p = find(d);
            Point at = p.getLocationOnScreen();
            ScanPreview pv = d.preview();
            int top = 18;
            double s = Math.min(p.getWidth() / (double) pv.steps(), (p.getHeight() - top) / (double) pv.rows());
            int w = (int) (pv.steps() * s), h = (int) (pv.rows() * s);
            int x = (p.getWidth() - w) / 2, y = top + (p.getHeight() - top - h) / 2;
            r[0] = new Rectangle(at.x + x + w / 10, at.y + y + h / 10, w * 8 / 10, h * 8 / 10);
        });
        BufferedImage img = new Robot().createScreenCapture(r[0]);
        int empty = ScanPreview.EMPTY, n = 0, full = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = img.getRGB(x, y);
                boolean isEmpty = Math.abs(((c >> 16) & 255) - ((empty >> 16) & 255)) <= TOL_EMPTY
                        && Math.abs(((c >> 8) & 255) - ((empty >> 8) & 255)) <= TOL_EMPTY
                        && Math.abs((c & 255) - (empty & 255)) <= TOL_EMPTY;
                n++;
                if (!isEmpty) full++;
            }
        }
        return full / (double) n;
    }

    static ImagePanel find(java.awt.Container c) {
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof ImagePanel p && "scan.preview.texture".equals(p.getName())) return p;
            if (k instanceof java.awt.Container cc) {
                ImagePanel p = find(cc);
                if (p != null) return p;
            }
        }
        return null;
    }
}
