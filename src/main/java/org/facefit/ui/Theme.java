package org.facefit.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import com.formdev.flatlaf.FlatLaf;
import com.formdev.flatlaf.FlatLightLaf;
import java.awt.Color;
import java.util.prefs.Preferences;

/** Light or dark FlatLaf, remembered in the user's preferences. */
enum Theme {
    LIGHT(new Color(0xEC, 0xEE, 0xF1)), DARK(new Color(0x2B, 0x2D, 0x31));

    private static final String KEY = "theme";
    /** The 3D view's background for this theme. */
    final Color viewBackground;

    Theme(Color viewBackground) {
        this.viewBackground = viewBackground;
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
        FlatLaf.updateUI();
    }

    static Preferences prefs() {
        return Preferences.userRoot().node("org/facefit/ui");
    }
}
