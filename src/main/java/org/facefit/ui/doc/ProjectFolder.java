package org.facefit.ui.doc;

import java.nio.file.Files;
import java.nio.file.Path;
import org.facefit.project.Project;

/**
 * Where a file dialog opens: the folder of the project file; for an untitled project the folder of
 * its mesh or texture file; otherwise the folder FaceFit was started in (never the home folder by
 * accident).
 */
public final class ProjectFolder {
    private ProjectFolder() {
    }

    /** The project's folder when it has a file, else {@code lastUsed} when there is one, else {@link #of(ProjectDocument)}. */
    public static Path of(ProjectDocument doc, Path lastUsed) {
        if (doc.file().isEmpty() && lastUsed != null && Files.isDirectory(lastUsed)) return lastUsed;
        return of(doc);
    }

    /** The folder for a file dialog of {@code doc}'s window. */
    public static Path of(ProjectDocument doc) {
        if (doc.file().isPresent()) {
            Path parent = doc.file().get().toAbsolutePath().getParent();
            if (parent != null && Files.isDirectory(parent)) return parent;
        }
        Project p = doc.project();
        for (String source : new String[] {p.meshSource(), p.textureSource()}) {
            Path f = source == null ? null : p.resolve(source);
            Path parent = f == null ? null : f.toAbsolutePath().getParent();
            if (parent != null && Files.isDirectory(parent)) return parent;
        }
        return Path.of("").toAbsolutePath();
    }
}
