package org.facefit.anthropometry;

/**
 * One source of norms: the rows of the measurement and proportion tables that come from the same
 * study and method. Norms from different sources are not mixed in one constraint set (the 3D
 * photogrammetry norms of Weinberg et al. 2016 run systematically smaller than Farkas's caliper norms).
 *
 * @param id          short name used on the command line and in reports
 * @param measurementSource the prefix of a measurement row's {@code source} column that marks this set
 * @param proportionSource  the text after "from " in a proportion row's {@code source} column
 * @param description one line for reports
 */
public record SourceSet(String id, String measurementSource, String proportionSource, String description) {
    /** 3D Facial Norms (3dMD stereophotogrammetry), US adults of European ancestry 18–25, means and SDs, M and F. */
    public static final SourceSet WEINBERG_2016 = new SourceSet("weinberg2016", "Weinberg SM et al. 2016",
            "Weinberg 2016 3DFN", "Weinberg et al. 2016, 3D Facial Norms (stereophotogrammetry, ages 18-25, M/F, with SD)");
    /** Farkas's caliper norms for North American White women 18–25, means only (secondary tabulation). */
    public static final SourceSet FARKAS_NAW_WOMEN = new SourceSet("farkas-naw", "Farkas LG et al. North American White women",
            "Farkas NAW women 18-25 (secondary tabulation)", "Farkas et al., North American White women 18-25 (calipers, means only)");
    /** Farkas 1994 values as quoted in Torch3vision's FaceModel.h, sex not stated, means only. */
    public static final SourceSet FARKAS_1994 = new SourceSet("farkas1994", "Farkas LG 1994 Anthropometry of the Head and Face",
            "Farkas 1994 via Torch3vision FaceModel.h", "Farkas 1994 via Torch3vision (calipers, sex not stated, means only)");

    /** Whether a measurement row's source belongs to this set. */
    public boolean ownsMeasurement(String source) {
        return source.startsWith(measurementSource);
    }

    /** Whether a proportion row's source belongs to this set. */
    public boolean ownsProportion(String source) {
        return source.contains("from " + proportionSource + " rows");
    }
}
