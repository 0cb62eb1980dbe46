package org.facefit.anthropometry;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class FaceMeasurerTest {
    private static final double EXACT = 1e-12;

    @Test
    void bundledTableLoadsAndSetsKeepToOneSource() {
        AnthropometryTable t = AnthropometryTable.embedded();
        assertEquals(64, t.landmarks().size());
        assertEquals(84, t.measurements().size());
        assertEquals(68, t.proportions().size());
        ConstraintSet m = t.constraintSet(SourceSet.WEINBERG_2016, "M");
        assertEquals(20, m.measurements().size());
        assertEquals(20, m.proportions().size());
        for (Measurement x : m.measurements()) {
            assertTrue(x.source().startsWith("Weinberg"), x.id());
            assertTrue(x.hasSd(), x.id());
        }
        ConstraintSet naw = t.constraintSet(SourceSet.FARKAS_NAW_WOMEN, "F");
        assertEquals(17, naw.measurements().size());
        assertEquals(20, naw.proportions().size());
        assertThrows(IllegalArgumentException.class, () -> t.constraintSet(SourceSet.FARKAS_NAW_WOMEN, "M"));
        assertThrows(IllegalArgumentException.class, () -> AnthropometryTable.source("nobody"));
    }

    /** Four landmarks at known positions (in dm): values computed by hand. */
    @Test
    void knownLandmarksGiveHandComputedValues() throws IOException {
        String lm = "code,name,description\nen_r,a,a\nen_l,b,b\nex_r,c,c\nex_l,d,d\nc,e,e\nsn,f,f\nls,g,g\nse,h,h\n";
        String ms = """
                id,from,to,kind,sex,mean,sd,unit,source
                ex-ex,ex_r,ex_l,width,M,90,4,mm,S1 x
                en-en,en_r,en_l,width,M,30,3,mm,S1 x
                ex-en,ex_r,en_r,width,M,30,2,mm,S1 x
                naso,c,sn|ls,angle,M,90,5,deg,S1 x
                se-depth,se,en_r|en_l,depth,M,10,2,mm,S1 x
                incl,en_r,ex_r,angle,M,0,1,deg,S1 x
                """;
        String ps = """
                id,numerator,denominator,sex,mean,sd,source
                ic,en-en,ex-ex,M,0.3,,derived: from S1 rows of x
                """;
        AnthropometryTable t = AnthropometryTable.read(in(lm), in(ms), in(ps));
        SourceSet s1 = new SourceSet("s1", "S1", "S1", "test");
        ConstraintSet set = t.constraintSet(s1, "M");
        assertEquals(1, set.proportions().size());
        // ex_r (-0.45, 0, 0), en_r (-0.16, 0.03, 0), en_l (0.16, 0, 0), ex_l (0.45, 0, 0.04), dm
        double[] pos = {
            -0.45, 0, 0, -0.16, 0.03, 0, 0.16, 0, 0, 0.45, 0, 0.04,
            0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.2};
        Map<String, Integer> ids = new LinkedHashMap<>();
        List<String> codes = List.of("ex_r", "en_r", "en_l", "ex_l", "c", "sn", "ls", "se");
        for (int i = 0; i < codes.size(); i++) ids.put(codes.get(i), i);
        AnthropometryReport r = new FaceMeasurer(set, 100).measure(pos, ids);
        double exex = Math.sqrt(90 * 90 + 4 * 4);
        assertEquals(exex, r.measurements().get(0).value(), EXACT);
        assertEquals(90, r.measurements().get(0).along(), EXACT);
        assertEquals((exex - 90) / 4, r.measurements().get(0).z(), EXACT);
        double enen = Math.sqrt(32 * 32 + 3 * 3);
        assertEquals(enen, r.measurements().get(1).value(), EXACT);
        assertEquals(Math.sqrt(29 * 29 + 3 * 3), r.measurements().get(2).value(), EXACT);
        assertEquals(90, r.measurements().get(3).value(), 1e-9);
        // se (0, 0, 20 mm) to the line en_r (-16, 3, 0) – en_l (16, 0, 0): |d × w| / |d|
        double[] d = {32, -3, 0}, w = {16, -3, 20};
        double cx = d[1] * w[2] - d[2] * w[1], cy = d[2] * w[0] - d[0] * w[2], cz = d[0] * w[1] - d[1] * w[0];
        assertEquals(Math.sqrt(cx * cx + cy * cy + cz * cz) / Math.sqrt(32 * 32 + 9), r.measurements().get(4).value(), 1e-9);
        // en_r → ex_r: 29 mm outward, 3 mm down
        assertEquals(Math.toDegrees(Math.atan2(-3, 29)), r.measurements().get(5).value(), 1e-9);
        AnthropometryReport.ProportionValue p = r.proportions().get(0);
        assertEquals(enen / exex, p.value(), EXACT);
        double sd = 0.3 * Math.sqrt(Math.pow(3.0 / 30, 2) + Math.pow(4.0 / 90, 2));
        assertTrue(p.sdEstimated());
        assertEquals(sd, p.sd(), EXACT);
        assertEquals((enen / exex - 0.3) / sd, p.z(), 1e-9);
    }

    @Test
    void missingLandmarksAreReportedNotThrown() {
        ConstraintSet set = AnthropometryTable.embedded().constraintSet(SourceSet.WEINBERG_2016, "F");
        AnthropometryReport r = new FaceMeasurer(set, 100).measure(new double[] {0, 0, 0, 1, 0, 0}, Map.of("ex_r", 0, "ex_l", 1));
        assertEquals(100, r.measurements().get(0).value(), EXACT);
        assertTrue(r.measurements().stream().skip(1).allMatch(m -> m.missing() != null));
        ObjectNode json = r.toJson(new ObjectMapper());
        assertEquals("weinberg2016", json.get("source").asText());
        assertTrue(json.get("measurements").get(1).get("value").isNull());
        assertNotNull(json.get("measurements").get(1).get("missing"));
        assertFalse(r.toTable().isEmpty());
    }

    @Test
    void badRowsNameTheFileAndRow() {
        String lm = "code,name,description\nen_r,a,a\n";
        String ms = "id,from,to,kind,sex,mean,sd,unit,source\nx,en_r,zz,width,M,1,1,mm,S\n";
        IOException e = assertThrows(IOException.class, () -> AnthropometryTable.read(in(lm), in(ms),
                in("id,numerator,denominator,sex,mean,sd,source\n")));
        assertEquals("measurements.csv: row 2 uses unknown landmark zz", e.getMessage());
    }

    private static ByteArrayInputStream in(String s) {
        return new ByteArrayInputStream(s.getBytes(StandardCharsets.UTF_8));
    }
}
