package org.facefit.ui.doc;

import java.util.List;
import java.util.prefs.Preferences;
import org.facefit.settings.Settings;

/**
 * The operator's preferences (Edit → Preferences…), in the node {@code org/facefit/ui} beside the
 * document's ({@link DocumentPrefs}): {@code units} (the length unit of mesh files, for the sizes the
 * window shows), {@code drag.depthModifier} (the modifier of a template drag that moves the depth h;
 * system property {@code facefit.depthModifier} overrides it), {@code recent.count} (entries of
 * File → Recent files) and the autosave interval ({@link DocumentPrefs#autosaveSeconds()}).
 */
public final class UserPrefs {
    /** Length units a mesh file may be in, with millimetres per unit. */
    public enum Units {
        MILLIMETRES("mm", 1), CENTIMETRES("cm", 10), DECIMETRES("dm", 100), METRES("m", 1000);

        private final String symbol;
        private final double mm;

        Units(String symbol, double mm) {
            this.symbol = symbol;
            this.mm = mm;
        }

        public String symbol() { return symbol; }
        public double millimetres() { return mm; }

        @Override public String toString() { return name().charAt(0) + name().substring(1).toLowerCase() + " (" + symbol + ")"; }
    }

    /** Modifiers a desktop leaves to applications on a drag, for the depth h (Alt+drag moves windows on many Linux desktops). */
    public static final List<String> DEPTH_MODIFIERS = List.of("ctrl", "alt", "meta", "altgraph");
    public static final String DEFAULT_DEPTH_MODIFIER = "ctrl";
    /** The preference key, shared with the editor's {@code DepthModifier}. */
    public static final String DEPTH_MODIFIER_KEY = "drag.depthModifier";
    public static final int DEFAULT_RECENT = 8, MAX_RECENT = 30;
    /** The embedded MakeHuman head is in decimetres. */
    public static final Units DEFAULT_UNITS = Units.DECIMETRES;

    private UserPrefs() {
    }

    public static Units units() {
        try {
            return Units.valueOf(DocumentPrefs.node().get("units", DEFAULT_UNITS.name()));
        } catch (IllegalArgumentException e) {
            return DEFAULT_UNITS;
        }
    }

    public static void setUnits(Units u) { DocumentPrefs.node().put("units", u.name()); }

    /** One of {@link #DEPTH_MODIFIERS}: the system property, else the preference, else {@value #DEFAULT_DEPTH_MODIFIER}. */
    public static String depthModifier() {
        String v = Settings.depthModifier().orElseGet(() -> DocumentPrefs.node().get(DEPTH_MODIFIER_KEY, DEFAULT_DEPTH_MODIFIER));
        return DEPTH_MODIFIERS.contains(v) ? v : DEFAULT_DEPTH_MODIFIER;
    }

    public static void setDepthModifier(String m) {
        if (!DEPTH_MODIFIERS.contains(m)) {
            throw new IllegalArgumentException("depth modifier must be one of " + DEPTH_MODIFIERS + ", got " + m);
        }
        DocumentPrefs.node().put(DEPTH_MODIFIER_KEY, m);
    }

    /** Entries of File → Recent files, 1..{@value #MAX_RECENT}. */
    public static int recentCount() {
        return Math.max(1, Math.min(MAX_RECENT, DocumentPrefs.node().getInt("recent.count", DEFAULT_RECENT)));
    }

    public static void setRecentCount(int n) { DocumentPrefs.node().putInt("recent.count", Math.max(1, Math.min(MAX_RECENT, n))); }

    /** The node itself (tests clear it). */
    static Preferences node() { return DocumentPrefs.node(); }
}
