package org.facefit.files;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Files written as one unit: committed together, a killed commit rolled forward, a killed staging removed. */
class FileGroupTest {
    @TempDir
    Path dir;

    private static long endedPid() throws Exception {
        Process p = new ProcessBuilder("true").start();
        p.waitFor();
        return p.pid();
    }

    private List<String> names() throws Exception {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(p -> p.getFileName().toString()).sorted().toList();
        }
    }

    @Test
    void commitMovesEveryFileAndLeavesNoStaging() throws Exception {
        try (FileGroup g = FileGroup.begin(dir, "p.json")) {
            Files.writeString(g.file("p.json"), "project");
            Files.writeString(g.file("p-mesh.obj"), "mesh");
            g.commit("p.json");
        }
        assertEquals(List.of("p-mesh.obj", "p.json"), names());
    }

    @Test
    void anUncommittedGroupChangesNothing() throws Exception {
        Files.writeString(dir.resolve("p.json"), "old");
        try (FileGroup g = FileGroup.begin(dir, "p.json")) {
            Files.writeString(g.file("p.json"), "new");
        }
        assertEquals(List.of("p.json"), names());
        assertEquals("old", Files.readString(dir.resolve("p.json")));
    }

    @Test
    void aCommitCutByAKillIsRolledForwardAndAStagingCutBeforeItsJournalRemoved() throws Exception {
        Files.writeString(dir.resolve("p.json"), "old project");
        Files.writeString(dir.resolve("p-mesh.obj"), "old mesh");
        // killed after moving the mesh, before moving the project
        Path journalled = Files.createDirectory(dir.resolve(".p.json.group." + endedPid()));
        Files.writeString(journalled.resolve("p.json"), "new project");
        Files.writeString(journalled.resolve(FileGroup.JOURNAL), "p-mesh.obj\np.json\n");
        Files.writeString(dir.resolve("p-mesh.obj"), "new mesh");
        // killed while writing, before its journal
        Path unjournalled = Files.createDirectory(dir.resolve(".p.json.group." + endedPid()));
        Files.writeString(unjournalled.resolve("p.json"), "half");
        Files.writeString(dir.resolve(".p.json." + endedPid() + ".123.tmp"), "stale");
        FileGroup.begin(dir, "p.json").close();
        assertEquals(List.of("p-mesh.obj", "p.json"), names());
        assertEquals("new project", Files.readString(dir.resolve("p.json")));
        assertEquals("new mesh", Files.readString(dir.resolve("p-mesh.obj")));
        assertFalse(Files.exists(unjournalled));
    }
}
