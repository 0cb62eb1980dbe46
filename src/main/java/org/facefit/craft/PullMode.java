package org.facefit.craft;

/**
 * How the result of a pull is rectified by the two-level face space (the paper's §3.2, Fig. 2).
 * {@link CraftRectifier} implements each mode.
 */
public enum PullMode {
    /** No face-space rectification: the Laplacian solve of Eq. 2 alone (for teaching and tests). */
    NONE,
    /** Only the working region r changes: it is replaced by its projection F_r into r's PCA space. */
    WORKING_REGION,
    /** Only region r changes: it becomes F_r/2 + G_r/2, G the projection of F_r into the global space. */
    REGIONAL,
    /** The change is propagated through the hierarchy to every region: the result lies in the global span. */
    GLOBAL;

    /** The mode named case-insensitively, with '-' for '_' ({@code working-region}). */
    public static PullMode parse(String s) {
        String k = s.trim().toUpperCase(java.util.Locale.ROOT).replace('-', '_');
        for (PullMode m : values()) if (m.name().equals(k)) return m;
        throw new IllegalArgumentException("unknown mode '" + s + "' (known: none, working-region, regional, global)");
    }

    /** The lower-case, hyphenated name used in scripts and on the command line. */
    public String id() {
        return name().toLowerCase(java.util.Locale.ROOT).replace('_', '-');
    }
}
