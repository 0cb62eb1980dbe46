package org.facefit.facespace;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.atomic.AtomicInteger;
import org.facefit.settings.Settings;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The default face space: built once, cached under a version key, read back identical. */
class FaceSpacesTest {
    @TempDir
    Path dir;

    @AfterEach
    void clearProperty() {
        System.clearProperty(Settings.CACHE_DIR);
    }

    @Test
    void defaultSpaceIsBuiltOnceThenReadFromTheCache() throws IOException {
        System.setProperty(Settings.CACHE_DIR, dir.toString());
        Path file = FaceSpaces.defaultFile();
        assertTrue(file.startsWith(dir), file.toString());
        Path stale = Files.createDirectories(file.getParent()).resolve("default-r0-00000000.fs");
        Files.writeString(stale, "an older version's space");
        assertTrue(file.getFileName().toString().matches("default-r" + FaceSpaces.RECIPE + "-[0-9a-f]{8}\\.fs"), file.toString());
        assertFalse(FaceSpaces.isCached());
        FaceSpace built = FaceSpaces.loadDefault();
        assertTrue(FaceSpaces.isCached());
        assertEquals(3260, built.vertexCount());
        assertEquals(PopulationSampler.Config.DEFAULT_COUNT, built.global().sampleCount());
        assertEquals(PcaBuilder.DEFAULT_KEEP, built.keepFraction());
        byte[] bytes = Files.readAllBytes(file);
        assertArrayEquals(FaceSpaceIO.encode(built), bytes);
        FaceSpace read = FaceSpaces.loadDefault();
        assertArrayEquals(bytes, FaceSpaceIO.encode(read));
        try (var files = Files.list(file.getParent())) {
            assertEquals(1, files.count(), "no temporary file or stale version left behind");
        }
    }

    @Test
    void keyIsStableAndNamesItsRecipe() {
        assertEquals(FaceSpaces.key(), FaceSpaces.key());
        assertTrue(FaceSpaces.key().startsWith("r" + FaceSpaces.RECIPE + "-"));
    }

    @Test
    void aCorruptCacheFileIsRebuiltAndReplaced() throws IOException {
        Path file = dir.resolve("facespace/x.fs");
        Files.createDirectories(file.getParent());
        Files.write(file, new byte[] {'F', 'F', 'S', 'P', 'A', 'C', 'E', 0, 1});
        AtomicInteger builds = new AtomicInteger();
        FaceSpace fs = FaceSpaces.loadOrBuild(file, () -> {
            builds.incrementAndGet();
            return FaceSpaceIOTest.small();
        });
        assertEquals(1, builds.get());
        assertArrayEquals(FaceSpaceIO.encode(fs), Files.readAllBytes(file));
        FaceSpaces.loadOrBuild(file, () -> {
            builds.incrementAndGet();
            return FaceSpaceIOTest.small();
        });
        assertEquals(1, builds.get(), "a valid cache file is read, not rebuilt");
    }

    @Test
    void anUnwritableCacheStillGivesTheSpace() throws IOException {
        Path notADir = Files.writeString(dir.resolve("plain-file"), "x");
        FaceSpace fs = FaceSpaces.loadOrBuild(notADir.resolve("sub/x.fs"), FaceSpaceIOTest::small);
        assertEquals(20, fs.vertexCount());
        assertNotEquals(0, fs.global().modeCount());
    }
}
