package org.facefit.ui.edit;

import java.awt.event.InputEvent;
import java.util.Locale;
import java.util.Optional;
import java.util.prefs.Preferences;
import org.facefit.settings.Settings;

/**
 * The key held during a template drag to change the curve's depth h instead of w. Ctrl by default:
 * desktops take Alt+drag (and Super+drag) to move windows, Ctrl+drag is left to the application.
 * Chosen by the system property {@code facefit.depthModifier} ({@link Settings#depthModifier()}), else
 * by the preference {@value #KEY} (node {@code org/facefit/ui}).
 */
public enum DepthModifier {
    CTRL(InputEvent.CTRL_DOWN_MASK, "Ctrl"),
    ALT(InputEvent.ALT_DOWN_MASK, "Alt"),
    META(InputEvent.META_DOWN_MASK, "Meta"),
    ALTGRAPH(InputEvent.ALT_GRAPH_DOWN_MASK, "AltGr");

    public static final String KEY = "drag.depthModifier";
    private final int mask;
    private final String label;

    DepthModifier(int mask, String label) {
        this.mask = mask;
        this.label = label;
    }

    /** Whether this key is held in {@code modifiers} ({@code InputEvent.*_DOWN_MASK} bits). */
    public boolean isDown(int modifiers) { return (modifiers & mask) != 0; }

    public int mask() { return mask; }

    /** "Ctrl", "Alt"… as the key is labelled. */
    public String label() { return label; }

    /** The configured modifier: the system property, else the preference, else {@link #CTRL}. */
    public static DepthModifier current() {
        Optional<String> s = Settings.depthModifier();
        if (s.isPresent()) return parse(s.get()).orElse(CTRL);
        return parse(WorkbenchSplit.node().get(KEY, "ctrl")).orElse(CTRL);
    }

    /** Remembers {@code m} for the next sessions. */
    public static void remember(DepthModifier m) {
        WorkbenchSplit.node().put(KEY, m.name().toLowerCase(Locale.ROOT));
    }

    static Optional<DepthModifier> parse(String s) {
        for (DepthModifier m : values()) if (m.name().equalsIgnoreCase(s.trim())) return Optional.of(m);
        return Optional.empty();
    }
}
