package org.facefit.anthropometry;

/**
 * A Farkas landmark as the table defines it: its code ({@code en_r}: {@code _r} / {@code _l} are the
 * subject's right / left), its name and its definition.
 */
public record LandmarkDefinition(String code, String name, String description) {
}
