package org.facefit.ui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.prefs.Preferences;
import org.facefit.ui.doc.UserPrefs;

/** The last files opened, newest first, kept in the user's preferences. */
final class RecentFiles {
    /** Slots kept in the preferences; the menu shows {@link UserPrefs#recentCount()} of them. */
    static final int MAX = UserPrefs.MAX_RECENT;
    private final Preferences prefs;

    RecentFiles(Preferences prefs) {
        this.prefs = prefs;
    }

    List<Path> list() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < count(); i++) {
            String s = prefs.get("recent." + i, null);
            if (s != null) out.add(Path.of(s));
        }
        return out;
    }

    void add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> l = all();
        l.remove(abs);
        l.add(0, abs);
        for (int i = 0; i < MAX; i++) {
            if (i < l.size()) prefs.put("recent." + i, l.get(i).toString());
            else prefs.remove("recent." + i);
        }
    }

    /** How many the menu lists: the preference {@code recent.count} of this node (Edit → Preferences…), 1..{@link #MAX}. */
    int count() {
        return Math.max(1, Math.min(MAX, prefs.getInt("recent.count", UserPrefs.DEFAULT_RECENT)));
    }

    private List<Path> all() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < MAX; i++) {
            String s = prefs.get("recent." + i, null);
            if (s != null) out.add(Path.of(s));
        }
        return out;
    }

    void clear() {
        for (int i = 0; i < MAX; i++) prefs.remove("recent." + i);
    }
}
