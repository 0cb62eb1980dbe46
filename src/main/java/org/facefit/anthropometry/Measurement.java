package org.facefit.anthropometry;

import java.util.List;
import java.util.stream.Stream;

/**
 * One facial measurement with its norm: a distance between two landmarks (with the axis it is
 * mostly along), a point-to-line depth, or an angle (Farkas 1994 definitions).
 *
 * @param id       Farkas-style name, e.g. {@code ex-ex}
 * @param from     first landmark code (e.g. {@code ex_r})
 * @param to       the other landmark(s): one for a distance or an inclination; two for a depth (the
 *                 line through them) or an angle ({@code c}–{@code sn}–{@code ls}: vertex {@code sn})
 * @param kind     what is measured
 * @param sex      M, F, MF (pooled) or U (not stated)
 * @param mean     the norm, in {@code unit}
 * @param sd       the standard deviation, or NaN when the source gives none
 * @param unit     mm or deg
 * @param source   the citation, as in the table
 */
public record Measurement(String id, String from, List<String> to, Kind kind, String sex, double mean, double sd,
                          String unit, String source) {
    /** What a measurement row measures. */
    public enum Kind {
        /** Mostly along x (left–right); the norm is the straight 3D distance. */
        WIDTH,
        /** Mostly along y (up–down); the norm is the straight 3D distance. */
        HEIGHT,
        /** Mostly along z (front–back), or the distance of {@code from} to the line through the two {@code to} points. */
        DEPTH,
        /** A straight 3D distance along no particular axis. */
        DISTANCE,
        /** An angle in degrees: at the first {@code to} landmark, or (one {@code to}) the inclination of from→to to the horizontal. */
        ANGLE;

        /** The axis the measurement mostly lies along (0 = x, 1 = y, 2 = z), or -1 for none. */
        public int axis() {
            return switch (this) {
                case WIDTH -> 0;
                case HEIGHT -> 1;
                case DEPTH -> 2;
                default -> -1;
            };
        }
    }

    public Measurement {
        to = List.copyOf(to);
    }

    /** Whether the source gives a standard deviation. */
    public boolean hasSd() {
        return !Double.isNaN(sd) && sd > 0;
    }

    /** Every landmark code the measurement uses. */
    public List<String> landmarks() {
        return Stream.concat(Stream.of(from), to.stream()).toList();
    }
}
