package org.facefit.ui.teach;

import static org.junit.jupiter.api.Assertions.*;

import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import javax.imageio.ImageIO;

import org.facefit.project.Project;
import org.facefit.teach.Stage;
import org.facefit.teach.StageFile;
import org.facefit.teach.TeachData;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Every stage exports a non-empty picture and a CSV whose rows are the stage's data. */
class StageExporterTest {
    /** A picture with content has many colours; a blank or one-colour export has a handful. */
    static final int MIN_DISTINCT_COLOURS = 200;
    /** Share of pixels that differ from the background: a picture, not an empty frame. */
    static final double MIN_DRAWN_SHARE = 0.05;
    static final double TOL_ROUND_TRIP = 0;

    static TeachData data;

    @BeforeAll
    static void compute() throws Exception {
        data = TeachFixture.defaultProject();
    }

    @Test
    void everyStageWritesPngAndCsv(@TempDir Path dir) throws Exception {
        List<StageFile> written = StageExporter.exportAll(data, dir);
        assertEquals(Stage.values().length, written.size());
        for (StageFile w : written) {
            BufferedImage img = ImageIO.read(w.png().toFile());
            assertNotNull(img, w.png() + " is not a PNG");
            assertEquals(StageExporter.WIDTH, img.getWidth());
            assertEquals(StageExporter.HEIGHT, img.getHeight());
            Set<Integer> colours = new HashSet<>();
            int drawn = 0, bg = StageDraw.BG.getRGB() & 0xFFFFFF;
            for (int y = 0; y < img.getHeight(); y += 2) for (int x = 0; x < img.getWidth(); x += 2) {
                int c = img.getRGB(x, y) & 0xFFFFFF;
                colours.add(c);
                if (c != bg) drawn++;
            }
            assertTrue(colours.size() >= MIN_DISTINCT_COLOURS, w.stage() + ": only " + colours.size() + " colours");
            assertTrue(drawn / (img.getWidth() * img.getHeight() / 4.0) >= MIN_DRAWN_SHARE, w.stage() + ": almost empty");

            List<List<String>> rows = parseCsv(Files.readString(w.csv()));
            List<String> header = rows.remove(0);
            assertEquals(expectedRows(w.stage()), rows.size(), w.stage() + " rows");
            assertEquals(rows.size(), w.rows());
            for (List<String> r : rows) assertEquals(header.size(), r.size(), w.stage() + ": ragged row " + r);
        }
    }

    /** Rows each stage must have, from the data's own sizes. */
    static int expectedRows(Stage s) {
        return switch (s) {
            case FEATURES -> data.features().size();
            case CONTOURS -> data.contours().stream().mapToInt(TeachData.Contour::size).sum();
            case FLATTENED, UVS -> data.regionVertices().length;
            case WEIGHTS -> data.weights().ring().length;
            case TRANSFER -> data.transfer().polygonSize();
            case TEXTURED -> data.regionTriangles().length;
            case TEMPLATE -> data.templates().stream().mapToInt(t -> t.parameters().size()).sum();
            // source row, one row per changed parameter, nine quality rows
            case REMAP -> data.remap() == null ? 0 : 1 + data.remap().changes().size() + 9;
        };
    }

    @Test
    void weightsCsvReproducesTheVertexFromItsFlattenedNeighbours(@TempDir Path dir) throws Exception {
        StageFile w = StageExporter.export(Stage.WEIGHTS, data, dir);
        List<List<String>> rows = parseCsv(Files.readString(w.csv()));
        List<String> h = rows.remove(0);
        int lam = h.indexOf("lambda_ij"), fx = h.indexOf("flat_x"), fy = h.indexOf("flat_y");
        double sum = 0, x = 0, y = 0;
        for (List<String> r : rows) {
            double l = Double.parseDouble(r.get(lam));
            sum += l;
            x += l * Double.parseDouble(r.get(fx));
            y += l * Double.parseDouble(r.get(fy));
        }
        int v = data.weights().vertex();
        assertEquals(1, sum, TeachPipelineTest.TOL_WEIGHTS);
        assertEquals(data.flatUV()[2 * v], x, TeachPipelineTest.TOL_REPRODUCE);
        assertEquals(data.flatUV()[2 * v + 1], y, TeachPipelineTest.TOL_REPRODUCE);
    }

    @Test
    void uvCsvRoundTripsExactly(@TempDir Path dir) throws Exception {
        StageFile w = StageExporter.export(Stage.UVS, data, dir);
        List<List<String>> rows = parseCsv(Files.readString(w.csv()));
        rows.remove(0);
        for (List<String> r : rows) {
            int v = Integer.parseInt(r.get(0));
            assertEquals(data.uv()[2 * v], Double.parseDouble(r.get(1)), TOL_ROUND_TRIP);
            assertEquals(data.uv()[2 * v + 1], Double.parseDouble(r.get(2)), TOL_ROUND_TRIP);
        }
    }

    @Test
    void everyStageHasTextAndEquation() {
        for (Stage s : Stage.values()) {
            assertFalse(s.explanation().isBlank());
            assertFalse(s.equation().isBlank());
            assertTrue(s.html().contains(s.title()));
        }
    }

    /** A small RFC 4180 reader (quoted cells with doubled quotes). */
    static List<List<String>> parseCsv(String text) {
        List<List<String>> out = new ArrayList<>();
        List<String> row = new ArrayList<>();
        StringBuilder cell = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (quoted) {
                if (c == '"' && i + 1 < text.length() && text.charAt(i + 1) == '"') { cell.append('"'); i++; }
                else if (c == '"') quoted = false;
                else cell.append(c);
            } else if (c == '"') quoted = true;
            else if (c == ',') { row.add(cell.toString()); cell.setLength(0); }
            else if (c == '\n') { row.add(cell.toString()); cell.setLength(0); out.add(row); row = new ArrayList<>(); }
            else cell.append(c);
        }
        assertTrue(row.isEmpty() && cell.length() == 0, "CSV must end with a newline");
        return out;
    }
}
