package org.facefit.ui.edit;

import java.awt.Component;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.util.prefs.Preferences;
import javax.swing.JSplitPane;

/**
 * The 3D view and the texture workspace side by side in a split whose divider the operator drags;
 * the share of the width the texture workspace takes is remembered in the preferences (node
 * {@code org/facefit/ui}, key {@value #KEY}) and restored in the next session.
 */
public final class WorkbenchSplit extends JSplitPane {
    public static final String KEY = "workspace.textureShare";
    /** The texture workspace's share of the width when nothing is remembered: as large as the 3D view. */
    public static final double DEFAULT_SHARE = 0.5;
    static final double MIN_SHARE = 0.15, MAX_SHARE = 0.85;
    private final Preferences prefs;
    private boolean restored;

    WorkbenchSplit(Component view, Component workspace, Preferences prefs) {
        super(HORIZONTAL_SPLIT, view, workspace);
        this.prefs = prefs;
        setName("workbench.split");
        setOneTouchExpandable(false);
        setContinuousLayout(true);
        double share = rememberedShare(prefs);
        setResizeWeight(1 - share);
        addComponentListener(new ComponentAdapter() {
            @Override public void componentResized(ComponentEvent e) { restoreOnce(); }
        });
        addPropertyChangeListener(DIVIDER_LOCATION_PROPERTY, e -> remember());
    }

    /** The preferences node shared with the rest of the window ({@code org/facefit/ui}). */
    static Preferences node() {
        return Preferences.userRoot().node("org/facefit/ui");
    }

    /** The remembered share, clamped, or {@link #DEFAULT_SHARE}. */
    public static double rememberedShare(Preferences prefs) {
        double s = prefs.getDouble(KEY, DEFAULT_SHARE);
        return Double.isFinite(s) ? Math.max(MIN_SHARE, Math.min(MAX_SHARE, s)) : DEFAULT_SHARE;
    }

    /** The share of the width the texture workspace takes now. */
    public double textureShare() {
        int total = getWidth() - getDividerSize();
        return total <= 0 ? rememberedShare(prefs) : 1 - (double) getDividerLocation() / total;
    }

    private void restoreOnce() {
        if (restored || getWidth() <= 0) return;
        restored = true;
        setDividerLocation(1 - rememberedShare(prefs));
    }

    private void remember() {
        if (!restored || getWidth() <= 0) return;
        double s = textureShare();
        if (s >= MIN_SHARE && s <= MAX_SHARE) prefs.putDouble(KEY, s);
    }
}
