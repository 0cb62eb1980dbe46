package org.facefit.ui.compare;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.util.Locale;

import javax.swing.JComponent;

/** A vertical colour bar with the heat-map's max (top), min (bottom) and a middle value, in data units. */
public final class ColorLegend extends JComponent {
    static final int BAR_WIDTH = 22, TOP = 30, BOTTOM = 24;
    private HeatMap map;
    private String title = "";

    public ColorLegend() {
        setPreferredSize(new Dimension(175, 300));
    }

    public void show(HeatMap m, String metric) {
        map = m;
        title = metric;
        repaint();
    }

    public HeatMap heatMap() { return map; }
    /** The label at the top (max), as drawn. */
    public String maxLabel() { return map == null ? "" : (map.clipped() ? "≥ " : "") + format(map.max()); }
    /** The label at the bottom (min), as drawn. */
    public String minLabel() { return map == null ? "" : (map.clipped() ? "≤ " : "") + format(map.min()); }

    static String format(double x) {
        double a = Math.abs(x);
        return a != 0 && (a >= 1e4 || a < 1e-3) ? String.format(Locale.ROOT, "%.3e", x) : String.format(Locale.ROOT, "%.4f", x);
    }

    @Override protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0;
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(getBackground());
        g.fillRect(0, 0, getWidth(), getHeight());
        if (map == null) return;
        g.setColor(getForeground());
        g.setFont(getFont().deriveFont(Font.BOLD, 11f));
        g.drawString(title, 4, 14);
        g.setFont(getFont().deriveFont(Font.PLAIN, 11f));
        g.drawString((map.scale() == HeatMap.Scale.LOG ? "log" : "linear") + (map.clipped() ? ", P5–P95" : ", full range"), 4, 26);
        int x = 6, h = getHeight() - TOP - BOTTOM;
        for (int y = 0; y < h; y++) {
            double t = 1 - y / (double) Math.max(1, h - 1);
            g.setColor(new Color(HeatMap.COLORS.rgb(t)));
            g.fillRect(x, TOP + y, BAR_WIDTH, 1);
        }
        g.setColor(getForeground());
        g.drawRect(x, TOP, BAR_WIDTH, h);
        int tx = x + BAR_WIDTH + 6;
        g.drawString(maxLabel(), tx, TOP + 10);
        g.drawString(format(map.valueAt(0.5)), tx, TOP + h / 2 + 4);
        g.drawString(minLabel(), tx, TOP + h);
        if (map.nanCount() > 0) g.drawString(map.nanCount() + " triangles: no value", 4, getHeight() - 6);
    }
}
