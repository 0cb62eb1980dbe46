package org.facefit.ui.edit;

/** Colours of correspondences: the same colour at both ends, chosen by id. */
public final class Palette {
    private static final int[] COLOURS = {
        0xE6194B, 0x3CB44B, 0xFFE119, 0x4363D8, 0xF58231, 0x911EB4,
        0x46F0F0, 0xF032E6, 0xBCF60C, 0xFABEBE, 0x008080, 0xE6BEFF,
    };
    /** Selected points and curves. */
    public static final int SELECTED = 0xFFFFFF;
    /** Template curves that are not selected. */
    public static final int CURVE = 0x30D0FF;
    /** The template curve under the mouse. */
    public static final int HOVER = 0xFFD000;
    /** A mesh point waiting for its texture end. */
    public static final int PENDING = 0xFF8000;

    private Palette() { }

    public static int of(int id) {
        return COLOURS[Math.floorMod(id, COLOURS.length)];
    }
}
