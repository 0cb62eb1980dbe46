package org.facefit.correspond;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The texture points a mapping can use (§4.2): each on the image, no two at the same place. The
 * barycentric map sends every feature point to its texture point; two points at one place collapse
 * the triangles between them (all points equal collapse the whole face, and the stretch becomes NaN),
 * and a point off the image samples nothing. Refused before anything is solved, naming the ids.
 */
public final class TexturePointChecks {
    /** How many ids a message names before it gives only the count. */
    static final int MAX_IDS_NAMED = 8;

    private TexturePointChecks() {
    }

    /**
     * Checks every correspondence's texture point against a {@code width} × {@code height} image.
     *
     * @throws IllegalArgumentException one line naming the offending correspondence ids
     */
    public static void check(Correspondences cs, int width, int height) {
        List<Integer> off = new ArrayList<>();
        Map<TexturePoint, Integer> seen = new HashMap<>();
        List<String> same = new ArrayList<>();
        int sameCount = 0;
        for (int i = 0; i < cs.size(); i++) {
            Correspondence c = cs.get(i);
            TexturePoint t = c.texture();
            if (!t.isInside(width, height)) {
                off.add(c.id());
                continue;
            }
            Integer first = seen.putIfAbsent(t, c.id());
            if (first != null) {
                sameCount++;
                if (same.size() < MAX_IDS_NAMED) same.add(first + "=" + c.id());
            }
        }
        if (!off.isEmpty()) {
            throw new IllegalArgumentException(off.size() + " texture point" + (off.size() == 1 ? " lies" : "s lie") + " off the "
                    + width + "x" + height + " image (correspondence ids " + ids(off) + ")");
        }
        if (sameCount > 0) {
            throw new IllegalArgumentException(sameCount + " texture point" + (sameCount == 1 ? " coincides" : "s coincide")
                    + " with another one, which would collapse the face (ids " + String.join(", ", same)
                    + (sameCount > same.size() ? ", …" : "") + "); move them apart on the texture");
        }
    }

    private static String ids(List<Integer> ids) {
        StringBuilder s = new StringBuilder();
        for (int i = 0; i < Math.min(ids.size(), MAX_IDS_NAMED); i++) s.append(i == 0 ? "" : ", ").append(ids.get(i));
        if (ids.size() > MAX_IDS_NAMED) s.append(String.format(Locale.ROOT, ", … %d more", ids.size() - MAX_IDS_NAMED));
        return s.toString();
    }
}
