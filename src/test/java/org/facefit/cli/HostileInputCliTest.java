package org.facefit.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.facefit.cli.InfoCommandTest.Run;
import org.facefit.project.Project;
import org.facefit.project.ProjectIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;

/**
 * The hostile corpus ({@link HostileCorpus}) through the commands, in-process: every case ends with
 * a non-zero exit and one line naming the file and the problem, never "internal error", never a
 * hang (each test has a deadline well under the 30 s any hostile input may take).
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS, threadMode = Timeout.ThreadMode.SEPARATE_THREAD)
class HostileInputCliTest {
    @TempDir
    Path dir;

    private HostileCorpus corpus() {
        return new HostileCorpus(dir);
    }

    /** One line on stderr, naming {@code file}, containing {@code problem}; not an internal error. */
    private static void assertOneLine(Run r, Path file, String problem) {
        assertNotEquals(0, r.code(), r.err());
        String err = r.err().strip();
        assertFalse(err.contains("internal error"), err);
        assertFalse(err.contains("\tat "), err);
        String last = err.lines().reduce((a, b) -> b).orElse("");
        if (file != null) assertTrue(last.contains(file.getFileName().toString()), last);
        assertTrue(last.contains(problem), last);
    }

    @Test
    void fifoFolderAndDeviceAreRefusedByInfoAndRender() throws Exception {
        Path fifo = corpus().fifo("pipe.obj");
        Path folder = Files.createDirectory(dir.resolve("folder.obj"));
        for (Path p : new Path[] {fifo, folder, Path.of("/dev/zero")}) {
            assertOneLine(InfoCommandTest.run("info", p.toString()), p, "not a regular file");
            assertOneLine(InfoCommandTest.run("render", "--mesh", p.toString(), "--out", dir.resolve("o.png").toString()), p, "not a regular file");
        }
        assertOneLine(InfoCommandTest.run("render", "--texture", fifo.toString(), "--out", dir.resolve("o.png").toString()), fifo, "FIFO");
    }

    @Test
    void aProjectWhoseMeshIsAFifoIsRefused() throws Exception {
        Path fifo = corpus().fifo("head.obj");
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("mesh", fifo.toString());
        Path p = corpus().text("fifo-project.json", j.toString());
        assertOneLine(InfoCommandTest.run("map", "--project", p.toString(), "--out", dir.resolve("m").toString()), fifo, "FIFO");
        Path projectFifo = corpus().fifo("pipe.json");
        assertOneLine(InfoCommandTest.run("map", "--project", projectFifo.toString(), "--out", dir.resolve("m").toString()), projectFifo, "FIFO");
    }

    @Test
    void damagedPngsAreErrors() throws IOException {
        HostileCorpus c = corpus();
        Path out = dir.resolve("o.png");
        assertOneLine(InfoCommandTest.run("render", "--texture", c.pngBadIhdrCrc().toString(), "--out", out.toString()), null, "IHDR is damaged (CRC");
        assertOneLine(InfoCommandTest.run("render", "--texture", c.pngBadIdatCrc().toString(), "--out", out.toString()), null, "IDAT is damaged (CRC");
        assertOneLine(InfoCommandTest.run("render", "--texture", c.pngUnknownCritical().toString(), "--out", out.toString()), null,
                "unknown critical chunk ZZZZ");
        assertOneLine(InfoCommandTest.run("render", "--texture", c.pngTruncated().toString(), "--out", out.toString()), null, "truncated PNG");
        assertFalse(Files.exists(out), "nothing written for a damaged texture");
    }

    @Test
    void decompressionBombsAreRefusedFromTheHeader() throws IOException {
        HostileCorpus c = corpus();
        Path bomb = c.pngBomb("bomb.png", 20000, 20000);
        assertTrue(Files.size(bomb) < 2_000_000, "the bomb is small on disk: " + Files.size(bomb));
        Path out = dir.resolve("o.png");
        assertOneLine(InfoCommandTest.run("render", "--texture", bomb.toString(), "--out", out.toString()), bomb, "too large");
        Path under = c.pngBomb("just-over.png", 8193, 8192);
        assertOneLine(InfoCommandTest.run("render", "--texture", under.toString(), "--out", out.toString()), under, "too large");
        Path points = c.text("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
        assertOneLine(InfoCommandTest.run("scan-import", "--texture", bomb.toString(), "--points", points.toString(), "--out",
                dir.resolve("scan").toString()), bomb, "too large");
        assertFalse(Files.exists(dir.resolve("scan").resolve("texture.png")));
    }

    @Test
    void bombsAreRefusedByEveryCommandThatReadsAPhoto() throws IOException {
        HostileCorpus c = corpus();
        Path bomb = c.pngBomb("bomb.png", 20000, 20000), under = c.pngBomb("declared.png", 16384, 16383);
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("texture", bomb.toString());
        Path p = c.text("bomb-project.json", j.toString());
        assertOneLine(InfoCommandTest.run("map", "--project", p.toString(), "--out", dir.resolve("m").toString()), bomb, "too large");
        for (Path b : new Path[] {bomb, under}) {
            assertOneLine(InfoCommandTest.run("landmarks", b.toString(), "--out", dir.resolve("l.json").toString()), b, "too large");
            assertOneLine(InfoCommandTest.run("new-project", "--photo", b.toString(), "--out", dir.resolve("p.json").toString()), b,
                    "too large");
            assertOneLine(InfoCommandTest.run("map", "--photo", b.toString(), "--out", dir.resolve("m").toString()), b, "too large");
        }
        assertFalse(Files.exists(dir.resolve("m")), "no output folder for a refused photo");
    }

    @Test
    void aJpegCutLateOrInAProjectIsAnError() throws IOException {
        HostileCorpus c = corpus();
        Path late = c.jpegCut("ninety.jpg", false, 0.9);
        assertOneLine(InfoCommandTest.run("render", "--texture", late.toString(), "--out", dir.resolve("o.png").toString()), late,
                "truncated JPEG");
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("texture", c.jpegCut("half.jpg", false, 0.5).toString());
        Path p = c.text("cut-project.json", j.toString());
        assertOneLine(InfoCommandTest.run("map", "--project", p.toString(), "--out", dir.resolve("m").toString()), null, "half.jpg: truncated JPEG");
        assertFalse(Files.exists(dir.resolve("m")), "nothing written for a damaged photo");
    }

    @Test
    void truncatedJpegsAndBmpsAreErrors() throws IOException {
        HostileCorpus c = corpus();
        Path out = dir.resolve("o.png");
        for (Path p : new Path[] {c.jpegCut("half.jpg", false, 0.5), c.jpegCut("third-progressive.jpg", true, 0.33)}) {
            assertOneLine(InfoCommandTest.run("render", "--texture", p.toString(), "--out", out.toString()), p, "truncated JPEG");
        }
        Path bmp = c.bmpTruncated();
        Run r = InfoCommandTest.run("render", "--texture", bmp.toString(), "--out", out.toString());
        assertOneLine(r, bmp, "truncated BMP");
        assertFalse(r.err().contains("(null)"), r.err());
    }

    @Test
    void absurdCoordinatesAreProblemsForInfoAndRefusedForUse() throws IOException {
        HostileCorpus c = corpus();
        Path huge = c.tetraWithVertex("huge.obj", "1 1 1e300");
        Run info = InfoCommandTest.run("info", huge.toString());
        assertEquals(3, info.code(), info.out() + info.err());
        assertTrue(info.out().contains("beyond"), info.out());
        assertFalse(info.out().contains("problems:    none"), info.out());
        Path overflow = c.tetraWithVertex("overflow.obj", "1e308 -1e308 1");
        Run o = InfoCommandTest.run("info", overflow.toString());
        assertEquals(3, o.code(), o.out());
        assertOneLine(InfoCommandTest.run("render", "--mesh", huge.toString(), "--out", dir.resolve("o.png").toString()), huge, "vertex 1");
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("mesh", huge.toString());
        Path p = c.text("huge-project.json", j.toString());
        assertOneLine(InfoCommandTest.run("map", "--project", p.toString(), "--out", dir.resolve("m").toString()), huge, "beyond");
    }

    @Test
    void emptyWhitespaceAndCommentOnlyObjsAreProblems() throws IOException {
        HostileCorpus c = corpus();
        for (Path p : new Path[] {c.text("empty.obj", ""), c.text("blank.obj", "  \n\t\n"), c.text("comments.obj", "# a\n# b\n")}) {
            assertOneLine(InfoCommandTest.run("info", p.toString()), p, "no geometry");
        }
    }

    @Test
    void hugeFaceIndexIsReportedAsWritten() throws IOException {
        Path p = corpus().text("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n");
        Run r = InfoCommandTest.run("info", p.toString());
        assertOneLine(r, p, "99999999999999999999 is out of range");
        assertFalse(r.err().contains("7766279631452241919"), r.err());
    }

    @Test
    void mtllibOutsideTheFolderIsNotFollowed() throws IOException {
        Path p = corpus().text("trav.obj", "mtllib ../../../../../../../../etc/passwd\n" + HostileCorpus.TETRA);
        Run r = InfoCommandTest.run("info", p.toString());
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("outside the OBJ file's folder"), r.out());
    }

    @Test
    void unknownEmbeddedSourceIsNamed() throws IOException {
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        j.put("mesh", "embedded:nothing");
        Path p = corpus().text("nothing.json", j.toString());
        assertOneLine(InfoCommandTest.run("map", "--project", p.toString(), "--out", dir.resolve("m").toString()), p, "embedded:nothing");
    }

    private Path projectWithTexturePoints(String name, double x, double y, boolean all) throws IOException {
        ObjectNode j = ProjectIO.toJson(Project.defaultProject());
        ArrayNode cs = (ArrayNode) j.get("correspondences");
        for (int i = 0; i < (all ? cs.size() : 2); i++) {
            ArrayNode t = ((ObjectNode) cs.get(i)).putArray("texture");
            t.add(x).add(y);
        }
        return corpus().text(name, j.toString());
    }

    @Test
    void degenerateTexturePointsAreRefusedWithTheirIds() throws IOException {
        Path m = dir.resolve("m");
        Run same = InfoCommandTest.run("map", "--project", projectWithTexturePoints("same.json", 100, 100, true).toString(), "--out", m.toString());
        assertOneLine(same, null, "coincide");
        assertTrue(same.err().contains("ids "), same.err());
        Run two = InfoCommandTest.run("map", "--project", projectWithTexturePoints("two.json", 120, 130, false).toString(), "--out", m.toString());
        assertOneLine(two, null, "1 texture point coincides");
        Run off = InfoCommandTest.run("map", "--project", projectWithTexturePoints("off.json", 1e308, 1e308, false).toString(), "--out", m.toString());
        assertOneLine(off, null, "off the");
        assertFalse(Files.exists(m.resolve("head.obj")), "nothing written");
    }

    @Test
    void absurdTemplateValueIsRefused() {
        Run r = InfoCommandTest.run("map", "--template", "mouth.L=-1e300", "--no-untangle", "--out", dir.resolve("m").toString());
        assertOneLine(r, null, "mouth.L=-1.0E300");
    }

    @Test
    void outputThatIsAnInputIsRefusedAndTheInputKept() throws IOException {
        Path mesh = corpus().text("x.obj", HostileCorpus.TETRA);
        byte[] before = Files.readAllBytes(mesh);
        assertOneLine(InfoCommandTest.run("render", "--mesh", mesh.toString(), "--out", mesh.toString()), mesh, "is the input --mesh");
        Path alias = dir.resolve("sub").resolve("..").resolve("x.obj");
        Files.createDirectories(dir.resolve("sub"));
        assertOneLine(InfoCommandTest.run("render", "--mesh", mesh.toString(), "--out", alias.toString()), mesh, "is the input --mesh");
        assertArrayEquals(before, Files.readAllBytes(mesh));
        Path png = corpus().png("t.png", 8, 8);
        byte[] pngBefore = Files.readAllBytes(png);
        assertOneLine(InfoCommandTest.run("render", "--texture", png.toString(), "--out", png.toString()), png, "is the input --texture");
        assertArrayEquals(pngBefore, Files.readAllBytes(png));
    }

    @Test
    void repeatedAndEmptyOptionsAreRefused() {
        assertOneLine(InfoCommandTest.run("render", "--out", dir.resolve("a.png").toString(), "--out", dir.resolve("b.png").toString()),
                null, "--out is given twice");
        assertOneLine(InfoCommandTest.run("map", "--no-untangle", "--no-untangle", "--out", dir.resolve("m").toString()), null, "given twice");
        Run empty = InfoCommandTest.run("render", "--out", "");
        assertOneLine(empty, null, "--out needs a value, got an empty one");
        assertFalse(empty.err().contains(".tmp"), empty.err());
    }

    @Test
    void fourHundredThousandCorrespondencesLoad() throws IOException {
        StringBuilder s = new StringBuilder("{\"format\":\"facefit-project\",\"version\":2,\"mesh\":\"embedded:generic-head\",")
                .append("\"texture\":\"embedded:portrait\",\"correspondences\":[");
        int n = 400_000;
        for (int i = 0; i < n; i++) {
            s.append(i == 0 ? "" : ",").append("{\"id\":").append(i).append(",\"mesh\":{\"vertex\":").append(i % 1000)
                    .append("},\"texture\":[").append(i % 512).append(',').append(i / 512 % 512).append("]}");
        }
        s.append("]}");
        Path p = corpus().text("many.json", s.toString());
        Project project = ProjectIO.read(p);
        assertEquals(n, project.correspondences().size());
        assertEquals(n - 1, project.correspondences().indexOf(n - 1));
    }
}
