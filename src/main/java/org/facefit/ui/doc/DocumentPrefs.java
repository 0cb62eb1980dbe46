package org.facefit.ui.doc;

import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.prefs.Preferences;
import org.facefit.settings.Settings;

/**
 * Preferences of the document handling (node {@code org/facefit/ui}, shared with the window):
 * {@code autosave.seconds} (default 60; system property {@code facefit.autosaveSeconds} overrides)
 * and {@code recovery.dir} (system property {@code facefit.recoveryDir} overrides).
 */
public final class DocumentPrefs {
    public static final int DEFAULT_AUTOSAVE_SECONDS = 60;
    /** Edits in a row after which the autosave writes without waiting for the interval. */
    public static final int BURST_EDITS = 20;

    private DocumentPrefs() {
    }

    static Preferences node() {
        return Preferences.userRoot().node("org/facefit/ui");
    }

    public static int autosaveSeconds() {
        return Settings.autosaveSeconds().orElseGet(() -> Math.max(1, node().getInt("autosave.seconds", DEFAULT_AUTOSAVE_SECONDS)));
    }

    public static void setAutosaveSeconds(int s) {
        node().putInt("autosave.seconds", Math.max(1, s));
    }

    public static Path recoveryDir() {
        Optional<String> p = Settings.recoveryDir();
        if (p.isPresent()) return Path.of(p.get());
        String pref = node().get("recovery.dir", null);
        if (pref != null && !pref.isBlank()) return Path.of(pref);
        return platformRecoveryDir();
    }

    static Path platformRecoveryDir() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        Path home = Path.of(System.getProperty("user.home"));
        if (os.contains("win")) {
            String local = System.getenv("LOCALAPPDATA");
            return (local != null ? Path.of(local) : home.resolve("AppData/Local")).resolve("FaceFit").resolve("recovery");
        }
        if (os.contains("mac")) return home.resolve("Library/Application Support/FaceFit/recovery");
        String xdg = System.getenv("XDG_DATA_HOME");
        return (xdg != null && !xdg.isBlank() ? Path.of(xdg) : home.resolve(".local/share")).resolve("facefit").resolve("recovery");
    }
}
