package org.facefit.anthropometry;

/**
 * A proportion index: the ratio of two measurements of the same source and sex, with its norm
 * (the ratio of the two means; Farkas 1994 indices).
 *
 * @param id          e.g. {@code intercanthal_index}
 * @param numerator   the id of the numerator measurement
 * @param denominator the id of the denominator measurement
 * @param sex         as the measurements
 * @param mean        the norm (a ratio)
 * @param sd          the SD as tabulated, or NaN (the tables give none: it needs the correlation of
 *                    numerator and denominator)
 * @param source      the citation, as in the table
 */
public record Proportion(String id, String numerator, String denominator, String sex, double mean, double sd, String source) {
}
