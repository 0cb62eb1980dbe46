package org.facefit.files;

import java.nio.file.Path;
import java.util.Locale;
import org.facefit.settings.Settings;

/**
 * The user's cache folder for FaceFit: files that can always be rebuilt (e.g. the default face
 * space) and may be deleted at any time. {@code facefit.cacheDir} overrides the platform's place:
 * {@code %LOCALAPPDATA%\FaceFit\cache} on Windows, {@code ~/Library/Caches/FaceFit} on macOS,
 * {@code $XDG_CACHE_HOME/facefit} (default {@code ~/.cache/facefit}) elsewhere.
 */
public final class UserCache {
    private UserCache() {
    }

    /** The cache folder (not created here). */
    public static Path folder() {
        return Settings.cacheDir().map(Path::of).orElseGet(UserCache::platformFolder);
    }

    static Path platformFolder() {
        String os = System.getProperty("os.name", "").toLowerCase(Locale.ROOT);
        Path home = Path.of(System.getProperty("user.home"));
        if (os.contains("win")) {
            String local = System.getenv("LOCALAPPDATA");
            return (local != null ? Path.of(local) : home.resolve("AppData/Local")).resolve("FaceFit").resolve("cache");
        }
        if (os.contains("mac")) return home.resolve("Library/Caches/FaceFit");
        String xdg = System.getenv("XDG_CACHE_HOME");
        return (xdg != null && !xdg.isBlank() ? Path.of(xdg) : home.resolve(".cache")).resolve("facefit");
    }
}
