package org.facefit.ui;

import static org.junit.jupiter.api.Assertions.*;

import java.nio.file.Path;
import java.util.List;
import java.util.prefs.Preferences;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** File → Recent files: newest first, no duplicates, at most {@link RecentFiles#MAX}. */
class RecentFilesTest {
    private final Preferences node = Preferences.userRoot().node("org/facefit/test/recent-" + ProcessHandle.current().pid());

    @AfterEach
    void removeNode() throws Exception {
        node.removeNode();
    }

    @Test
    void newestFirstWithoutDuplicatesAndBounded() {
        RecentFiles r = new RecentFiles(node);
        assertEquals(List.of(), r.list());
        for (int i = 0; i < RecentFiles.MAX + 3; i++) r.add(Path.of("/data/f" + i + ".obj"));
        r.add(Path.of("/data/f5.obj"));
        List<Path> l = r.list();
        assertEquals(r.count(), l.size());
        assertEquals(Path.of("/data/f5.obj"), l.get(0));
        assertEquals(Path.of("/data/f" + (RecentFiles.MAX + 2) + ".obj"), l.get(1));
        assertEquals(l.size(), l.stream().distinct().count());
        r.clear();
        assertEquals(List.of(), new RecentFiles(node).list());
    }

    @Test
    void theMenuListsAsManyAsThePreferenceSays() {
        RecentFiles r = new RecentFiles(node);
        for (int i = 0; i < 10; i++) r.add(Path.of("/data/g" + i + ".obj"));
        node.putInt("recent.count", 3);
        assertEquals(List.of(Path.of("/data/g9.obj"), Path.of("/data/g8.obj"), Path.of("/data/g7.obj")), r.list());
        node.putInt("recent.count", 10);
        assertEquals(10, r.list().size(), "entries beyond a smaller count are kept");
    }

    @Test
    void relativePathsAreStoredAbsolute() {
        RecentFiles r = new RecentFiles(node);
        r.add(Path.of("some/head.obj"));
        assertTrue(r.list().get(0).isAbsolute());
        assertEquals(Path.of("some/head.obj").toAbsolutePath().normalize(), r.list().get(0));
    }
}
