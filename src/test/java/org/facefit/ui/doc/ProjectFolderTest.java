package org.facefit.ui.doc;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** File dialogs open in the project's folder, not the home folder. */
class ProjectFolderTest {
    @TempDir
    Path dir;

    @Test
    void theProjectFileFolderWinsThenTheLastUsedThenTheStartFolder() throws Exception {
        Path elsewhere = Files.createDirectories(dir.resolve("elsewhere"));
        ProjectDocument untitled = new ProjectDocument(Project.defaultProject());
        assertEquals(Path.of("").toAbsolutePath(), ProjectFolder.of(untitled), "embedded sources: the start folder");
        assertEquals(elsewhere, ProjectFolder.of(untitled, elsewhere), "untitled: the folder used last");
        Path projects = Files.createDirectories(dir.resolve("projects"));
        ProjectDocument saved = new ProjectDocument(Project.defaultProject());
        saved.saveAs(projects.resolve("alice" + DocumentFiles.EXTENSION));
        assertEquals(projects, ProjectFolder.of(saved, elsewhere), "a saved project: its own folder, whatever was used last");
    }
}
