package org.facefit.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import com.formdev.flatlaf.FlatLaf;
import com.formdev.flatlaf.FlatLightLaf;
import java.util.prefs.Preferences;
import org.facefit.render.SceneRenderer;
import java.awt.Window;
import org.facefit.ui.view.GLView;

/** Light or dark FlatLaf, remembered in the user's preferences. */
enum Theme {
    LIGHT(GLView.LIGHT_BACKGROUND_TOP, GLView.LIGHT_BACKGROUND_BOTTOM),
            DARK(SceneRenderer.DEFAULT_BACKGROUND_TOP, SceneRenderer.DEFAULT_BACKGROUND_BOTTOM);

    private static final String KEY = "theme";
    /**
     * The 3D view's background gradient for this theme, top and bottom (0xRRGGBB). Mid-grey even in the
     * light theme: the renderer draws wireframe-only edges light, and a light head needs contrast.
     */
    final int viewTop, viewBottom;

    Theme(int viewTop, int viewBottom) {
        this.viewTop = viewTop;
        this.viewBottom = viewBottom;
    }

    static Theme remembered() {
        try {
            return valueOf(prefs().get(KEY, LIGHT.name()));
        } catch (IllegalArgumentException e) {
            return LIGHT;
        }
    }

    void remember() {
        prefs().put(KEY, name());
    }

    /** Installs the look and feel; on the event thread, before or after windows exist. */
    void install() {
        if (this == DARK) FlatDarkLaf.setup();
        else FlatLightLaf.setup();
        if (Window.getWindows().length > 0) FlatLaf.updateUI();
    }

    static Preferences prefs() {
        return Preferences.userRoot().node("org/facefit/ui");
    }
}
