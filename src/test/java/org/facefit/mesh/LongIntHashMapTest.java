package org.facefit.mesh;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.HashMap;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;

class LongIntHashMapTest {
    @Test
    void agreesWithHashMapThroughGrowth() {
        LongIntHashMap m = new LongIntHashMap(4);
        Map<Long, Integer> ref = new HashMap<>();
        Random rnd = new Random(11);
        for (int i = 0; i < 50_000; i++) {
            // Few distinct keys relative to draws, and clustered ones (edge-like keys lo << 32 | hi).
            long key = ((long) rnd.nextInt(200) << 32) | rnd.nextInt(300);
            Integer expected = ref.putIfAbsent(key, i);
            assertEquals(expected == null ? LongIntHashMap.MISSING : expected, m.putIfAbsent(key, i));
        }
        assertEquals(ref.size(), m.size());
        for (Map.Entry<Long, Integer> e : ref.entrySet()) assertEquals((int) e.getValue(), m.get(e.getKey()));
        assertEquals(LongIntHashMap.MISSING, m.get(-1L));
    }
}
