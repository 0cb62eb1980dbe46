package org.facefit.ui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;

/** The last files opened, newest first, kept in the user's preferences. */
final class RecentFiles {
    static final int MAX = 8;
    private final Preferences prefs;

    RecentFiles(Preferences prefs) {
        this.prefs = prefs;
    }

    List<Path> list() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String s = prefs.get("recent." + i, null);
            if (s != null) out.add(Path.of(s));
        }
        return out;
    }

    void add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> l = list();
        l.remove(abs);
        l.add(0, abs);
        for (int i = 0; i < MAX; i++) {
            if (i < l.size()) prefs.put("recent." + i, l.get(i).toString());
            else prefs.remove("recent." + i);
        }
    }

    void clear() {
        for (int i = 0; i < MAX; i++) prefs.remove("recent." + i);
    }
}
