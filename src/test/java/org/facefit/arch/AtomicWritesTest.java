package org.facefit.arch;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * Every file FaceFit writes goes through {@code files.AtomicFiles} (temporary file, fsync, rename) or
 * {@code image.io.ImageFiles}, which uses it: no source outside those two packages opens a file for
 * writing itself.
 */
class AtomicWritesTest {
    static final Path SOURCES = Path.of("src/main/java/org/facefit");
    static final List<String> ALLOWED = List.of("files/", "image/io/");
    /** Ways of writing a file in place. */
    static final Pattern DIRECT = Pattern.compile(
            "(?<!AtomicFiles\\.)\\bFiles\\.(write|writeString|newOutputStream|newBufferedWriter)\\("
            + "|ImageIO\\.write\\(|new (FileOutputStream|FileWriter|RandomAccessFile)\\(|new PrintWriter\\(\\s*(new File|Path|\\w+\\.toFile)");

    @Test
    void noSourceWritesAFileInPlace() throws IOException {
        assertTrue(Files.isDirectory(SOURCES), SOURCES.toAbsolutePath().toString());
        List<String> found = new ArrayList<>();
        try (Stream<Path> s = Files.walk(SOURCES)) {
            for (Path p : s.filter(f -> f.toString().endsWith(".java")).toList()) {
                String rel = SOURCES.relativize(p).toString().replace('\\', '/');
                if (ALLOWED.stream().anyMatch(rel::startsWith)) continue;
                List<String> lines = Files.readAllLines(p);
                for (int i = 0; i < lines.size(); i++) {
                    if (DIRECT.matcher(lines.get(i)).find()) found.add(rel + ":" + (i + 1) + ": " + lines.get(i).strip());
                }
            }
        }
        assertEquals(List.of(), found, "write through files.AtomicFiles or image.io.ImageFiles");
    }

    @Test
    void thePatternSeesADirectWrite() {
        assertTrue(DIRECT.matcher("Files.writeString(csv, t.toCsv());").find());
        assertTrue(DIRECT.matcher("if (!ImageIO.write(img, \"png\", f)) {").find());
        assertTrue(!DIRECT.matcher("AtomicFiles.write(csv, bytes, true);").find());
    }
}
