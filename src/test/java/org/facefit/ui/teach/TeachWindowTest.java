package org.facefit.ui.teach;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.EventQueue;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;

import javax.imageio.ImageIO;
import javax.swing.JComponent;
import javax.swing.KeyStroke;

import org.facefit.project.Project;
import org.facefit.teach.Stage;
import org.facefit.teach.StageFile;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;
import org.facefit.ui.compare.CompareWindow;
import org.facefit.ui.compare.DistortionMetric;
import org.facefit.ui.compare.HeatMap;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.Tag;

/**
 * The stepper and the compare window on screen (Xvfb): steps through every stage with the key
 * bindings, clicks a vertex, turns the heat-map on and checks that the 3D view's pixels changed.
 * Screenshots: target/screenshots/teach-*.png, compare-*.png.
 */
@Tag("window")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class TeachWindowTest {
    /** Mean per-pixel change (0..765) that counts as "the picture changed". */
    static final double MIN_MEAN_CHANGE = 10;
    /** A stage picture on screen has at least this many colours (not blank). */
    static final int MIN_COLOURS = 200;
    static final long TIMEOUT_S = 30;
    static final Path SHOTS = Path.of("target", "screenshots");

    static TeachData data;
    static Robot robot;
    static TeachDialog dialog;
    static CompareWindow compare;

    @BeforeAll
    static void setUp() throws Exception {
        Files.createDirectories(SHOTS);
        robot = new Robot();
        data = TeachFixture.defaultProject();
    }

    @AfterAll
    static void close() throws Exception {
        WRITER.shutdown();
        assertTrue(WRITER.awaitTermination(TIMEOUT_S, TimeUnit.SECONDS), "screenshots not written");
        EventQueue.invokeAndWait(() -> {
            if (dialog != null) dialog.dispose();
            if (compare != null) compare.dispose();
        });
    }

    @Test
    @Order(1)
    void stepsThroughEveryStageWithTheKeys() throws Exception {
        // the menu's path: copy the project, compute in the background, show when done
        EventQueue.invokeAndWait(() -> {
            dialog = TeachDialog.open(null, Project.defaultProject());
            dialog.setSize(1280, 800);
            dialog.setLocation(20, 20);
        });
        assertTrue(dialog.ready().await(TIMEOUT_S, TimeUnit.SECONDS));
        for (Stage s : Stage.values()) {
            AtomicReference<Stage> shown = new AtomicReference<>();
            EventQueue.invokeAndWait(() -> shown.set(dialog.stage()));
            assertEquals(s, shown.get());
            BufferedImage shot = capture(dialog.getBounds(), s.fileStem() + ".png");
            assertTrue(colours(shot) >= MIN_COLOURS, s + ": the stage looks blank");
            EventQueue.invokeAndWait(() -> press(dialog.getRootPane(), "RIGHT"));
        }
        // at the end Right does nothing, Left goes back, Home to the first
        EventQueue.invokeAndWait(() -> press(dialog.getRootPane(), "RIGHT"));
        EventQueue.invokeAndWait(() -> assertEquals(Stage.REMAP, dialog.stage()));
        EventQueue.invokeAndWait(() -> press(dialog.getRootPane(), "LEFT"));
        EventQueue.invokeAndWait(() -> assertEquals(Stage.TEMPLATE, dialog.stage()));
        EventQueue.invokeAndWait(() -> press(dialog.getRootPane(), "HOME"));
        EventQueue.invokeAndWait(() -> assertEquals(Stage.FEATURES, dialog.stage()));
    }

    @Test
    @Order(2)
    void clickingTheFlattenedDiscChoosesAVertex() throws Exception {
        EventQueue.invokeAndWait(() -> dialog.setStage(Stage.WEIGHTS));
        robot.waitForIdle();
        AtomicReference<Point> at = new AtomicReference<>();
        AtomicReference<Integer> expected = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            JComponent canvas = canvas();
            int x = canvas.getWidth() / 4 + 35, y = canvas.getHeight() / 2 - 50;
            expected.set(new StagePainter(dialog.data()).pickFlatVertex(Stage.WEIGHTS, canvas.getWidth(), canvas.getHeight(), x, y, 12));
            Point p = canvas.getLocationOnScreen();
            at.set(new Point(p.x + x, p.y + y));
        });
        assertTrue(expected.get() >= 0, "an interior vertex lies near the click");
        robot.mouseMove(at.get().x, at.get().y);
        robot.mousePress(InputEvent.BUTTON1_DOWN_MASK);
        robot.mouseRelease(InputEvent.BUTTON1_DOWN_MASK);
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> assertEquals(expected.get().intValue(), dialog.data().weights().vertex()));
        capture(dialog.getBounds(), "teach-4-weights-clicked.png");
        // Export stage… writes the clicked vertex's weights
        Path out = Files.createTempDirectory("teach-export");
        AtomicReference<java.util.List<StageFile>> written = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            try { written.set(dialog.export(out, false)); } catch (java.io.IOException e) { throw new java.io.UncheckedIOException(e); }
        });
        assertEquals(1, written.get().size());
        assertEquals(dialog.data().weights().ring().length, written.get().get(0).rows());
        assertTrue(Files.readString(written.get().get(0).csv()).lines().skip(1).allMatch(l -> l.startsWith(expected.get() + ",")));
        TeachData.VertexWeights w = dialog.data().weights();
        double sum = 0;
        for (double l : w.lambda()) sum += l;
        assertEquals(1, sum, TeachPipelineTest.TOL_WEIGHTS);
    }

    @Test
    @Order(3)
    void compareWithoutAndWithTemplatesAndHeatMap() throws Exception {
        EventQueue.invokeAndWait(() -> {
            compare = new CompareWindow();
            compare.setSize(1280, 800);
            compare.setLocation(10, 10);
            compare.setVisible(true);
            compare.show(data);
        });
        assertTrue(compare.withoutView().diagnostics().firstPaint().await(TIMEOUT_S, TimeUnit.SECONDS), "left view never drew");
        assertTrue(compare.withView().diagnostics().firstPaint().await(TIMEOUT_S, TimeUnit.SECONDS), "right view never drew");
        EventQueue.invokeAndWait(() -> compare.setZoomed(true));
        robot.waitForIdle();
        capture(compare.getBounds(), "compare-mouth.png");
        BufferedImage before = viewPixels();
        EventQueue.invokeAndWait(() -> {
            compare.setScale(HeatMap.Scale.LOG);
            compare.setRange(HeatMap.Range.FULL);
            compare.setMetric(DistortionMetric.ANGLE_DISTORTION);
            compare.setHeatMap(true);
        });
        robot.waitForIdle();
        BufferedImage after = viewPixels();
        double change = meanChange(before, after);
        assertTrue(change >= MIN_MEAN_CHANGE, "heat-map changed the view by only " + change);
        Thread.sleep(300);
        capture(compare.getBounds(), "compare-heatmap.png");
        // the legend spans both mappings' finite values
        double min = Double.POSITIVE_INFINITY, max = Double.NEGATIVE_INFINITY;
        for (double[] v : new double[][] {DistortionMetric.ANGLE_DISTORTION.values(data.quality()), DistortionMetric.ANGLE_DISTORTION.values(data.remap().qualityAfter())}) {
            for (double x : v) if (Double.isFinite(x) && x > 0) { min = Math.min(min, x); max = Math.max(max, x); }
        }
        HeatMap shown = compare.legend().heatMap();
        assertEquals(min, shown.min());
        assertEquals(max, shown.max());
        EventQueue.invokeAndWait(() -> compare.setRange(HeatMap.Range.ROBUST));
        Thread.sleep(300);
        capture(compare.getBounds(), "compare-heatmap-robust.png");
        EventQueue.invokeAndWait(() -> { compare.setZoomed(false); compare.setHeatMap(false); });
        robot.waitForIdle();
        Thread.sleep(300);
        capture(compare.getBounds(), "compare-side-by-side.png");
    }

    /** The left 3D view read back in its GL context (on the event thread, where the canvas made it current). */
    private static BufferedImage viewPixels() throws Exception {
        AtomicReference<BufferedImage> img = new AtomicReference<>();
        AtomicReference<Exception> err = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> {
            try { img.set(compare.withoutView().snapshot()); } catch (Exception e) { err.set(e); }
        });
        if (err.get() != null) throw err.get();
        return img.get();
    }

    @Test
    @Order(4)
    void metricsFollowALiveSession() throws Exception {
        TeachPipeline.Inputs in = TeachPipeline.load(Project.defaultProject());
        org.facefit.mapping.MappingSession session = new org.facefit.mapping.MappingSession(Project.defaultProject(), in.mesh(), in.texture().width, in.texture().height);
        session.solve();
        session.fitTemplates();
        compare.follow(session);
        String t = org.facefit.mapping.MappingSession.MOUTH;
        double[] p = session.templateParameters(t);
        int k = session.templateParameterNames(t).indexOf("h_middle2");
        p[k] *= 1.5;
        session.setTemplateParameters(t, p);
        session.endDrag();
        org.facefit.quality.MappingQuality expected = session.faceQuality();
        robot.waitForIdle();
        EventQueue.invokeAndWait(() -> { });
        AtomicReference<org.facefit.quality.MappingQuality> shown = new AtomicReference<>();
        EventQueue.invokeAndWait(() -> shown.set(compare.metrics().with()));
        assertEquals(expected.stretchL2(), shown.get().stretchL2());
        assertEquals(expected.angleDistortionMean(), shown.get().angleDistortionMean());
        assertEquals(expected.featureErrorMaxPx(), shown.get().featureErrorMaxPx());
    }

    private static JComponent canvas() {
        // the stepper's canvas is the left component of its split pane
        javax.swing.JSplitPane split = (javax.swing.JSplitPane) dialog.getContentPane().getComponent(0);
        return (JComponent) split.getLeftComponent();
    }

    private static void press(JComponent root, String key) {
        Object name = root.getInputMap(JComponent.WHEN_IN_FOCUSED_WINDOW).get(KeyStroke.getKeyStroke(key));
        assertNotNull(name, "no binding for " + key);
        root.getActionMap().get(name).actionPerformed(new ActionEvent(root, ActionEvent.ACTION_PERFORMED, key));
    }

    /** Screenshot files are written on this thread while the test goes on (PNG encoding is slow). */
    static final java.util.concurrent.ExecutorService WRITER = java.util.concurrent.Executors.newSingleThreadExecutor();

    private static BufferedImage capture(Rectangle r, String name) throws Exception {
        robot.waitForIdle();
        BufferedImage img = robot.createScreenCapture(r);
        WRITER.submit(() -> ImageIO.write(img, "png", SHOTS.resolve(name).toFile()));
        return img;
    }

    private static int colours(BufferedImage img) {
        java.util.Set<Integer> s = new java.util.HashSet<>();
        for (int y = 0; y < img.getHeight(); y += 3) for (int x = 0; x < img.getWidth(); x += 3) s.add(img.getRGB(x, y));
        return s.size();
    }

    private static double meanChange(BufferedImage a, BufferedImage b) {
        assertEquals(a.getWidth(), b.getWidth());
        long sum = 0;
        for (int y = 0; y < a.getHeight(); y++) for (int x = 0; x < a.getWidth(); x++) {
            int p = a.getRGB(x, y), q = b.getRGB(x, y);
            sum += Math.abs(((p >> 16) & 255) - ((q >> 16) & 255)) + Math.abs(((p >> 8) & 255) - ((q >> 8) & 255)) + Math.abs((p & 255) - (q & 255));
        }
        return sum / (double) (a.getWidth() * a.getHeight());
    }
}
