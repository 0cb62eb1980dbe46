package org.facefit.facespace;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import org.facefit.data.EmbeddedData;

/**
 * The map between the embedded head's vertices and the full MakeHuman hm08 body mesh
 * ({@value #RESOURCE}: for each head vertex, in file order, its hm08 index), so that hm08 morph
 * targets apply to the head.
 */
public final class HeadIndexMap {
    public static final String RESOURCE = "/org/facefit/data/head/hm08_head_only_to_hm08_index.txt";

    private final int[] headToHm08;
    private final int[] hm08ToHead;

    HeadIndexMap(int[] headToHm08) {
        this.headToHm08 = headToHm08.clone();
        int max = Arrays.stream(headToHm08).max().orElse(-1);
        hm08ToHead = new int[max + 1];
        Arrays.fill(hm08ToHead, -1);
        for (int i = 0; i < headToHm08.length; i++) hm08ToHead[headToHm08[i]] = i;
    }

    /** The bundled map (3,260 head vertices). */
    public static HeadIndexMap embedded() {
        try (InputStream in = EmbeddedData.open(RESOURCE)) {
            BufferedReader r = new BufferedReader(new InputStreamReader(in, StandardCharsets.UTF_8));
            int[] a = r.lines().map(String::trim).filter(s -> !s.isEmpty()).mapToInt(Integer::parseInt).toArray();
            return new HeadIndexMap(a);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** Number of head vertices. */
    public int headVertexCount() { return headToHm08.length; }

    /** The head vertex of an hm08 vertex, or -1 when it is not part of the head. */
    public int headVertex(int hm08) {
        return hm08 >= 0 && hm08 < hm08ToHead.length ? hm08ToHead[hm08] : -1;
    }

    /** The hm08 vertex of a head vertex. */
    public int hm08Vertex(int head) { return headToHm08[head]; }
}
