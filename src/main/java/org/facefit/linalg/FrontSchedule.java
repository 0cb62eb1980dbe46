package org.facefit.linalg;

import java.util.ArrayList;
import java.util.List;
import java.util.PriorityQueue;

/**
 * Subtree-to-thread mapping for {@link SupernodalLu} (George, Liu and Ng 1989): the supernodal
 * elimination tree is split from the top, always at the subtree with the most work, until there
 * are several independent subtrees per thread none of which dominates; the subtrees are dealt to
 * the threads largest first (to the least loaded), and the supernodes above them are factored
 * afterwards on one thread. The work of a supernode is taken as k·m² (k pivots, front size m).
 */
final class FrontSchedule {
    private FrontSchedule() {
    }

    /**
     * The supernodes of each thread then of the top part, each in ascending (topological) order;
     * just the top part, holding everything, when one thread is asked for or the work is below
     * {@code minWork}.
     */
    static int[][] of(SupernodalStructure st, int threads, double minWork) {
        int ns = st.count;
        double[] work = new double[ns];
        double total = 0;
        for (int s = 0; s < ns; s++) {
            double m = st.size(s);
            work[s] += st.columns(s) * m * m;
            total += st.columns(s) * m * m;
            if (st.parent[s] >= 0) work[st.parent[s]] += work[s];
        }
        if (threads < 2 || total < minWork) {
            int[] all = new int[ns];
            for (int s = 0; s < ns; s++) all[s] = s;
            return new int[][] {all};
        }
        List<List<Integer>> kids = new ArrayList<>(ns);
        for (int s = 0; s < ns; s++) kids.add(new ArrayList<>(2));
        PriorityQueue<Integer> cand = new PriorityQueue<>((x, y) -> Double.compare(work[y], work[x]));
        double candWork = 0;
        for (int s = 0; s < ns; s++) {
            if (st.parent[s] >= 0) kids.get(st.parent[s]).add(s);
            else { cand.add(s); candWork += work[s]; }
        }
        boolean[] top = new boolean[ns];
        for (int splits = 0; splits < 256 && !cand.isEmpty(); splits++) {
            int big = cand.peek();
            if (cand.size() >= 4 * threads && work[big] <= candWork / (2 * threads)) break;
            if (kids.get(big).isEmpty()) break;
            cand.poll();
            top[big] = true;
            double own = st.columns(big) * (double) st.size(big) * st.size(big);
            candWork -= own;
            for (int c : kids.get(big)) cand.add(c);
        }
        int[] owner = new int[ns];
        double[] load = new double[threads];
        List<Integer> sorted = new ArrayList<>(cand);
        sorted.sort((x, y) -> Double.compare(work[y], work[x]));
        java.util.Arrays.fill(owner, -1);
        for (int s : sorted) {
            int t = 0;
            for (int u = 1; u < threads; u++) if (load[u] < load[t]) t = u;
            owner[s] = t;
            load[t] += work[s];
        }
        for (int s = ns - 1; s >= 0; s--) {
            if (owner[s] < 0 && !top[s] && st.parent[s] >= 0) owner[s] = owner[st.parent[s]];
        }
        int[] count = new int[threads + 1];
        for (int s = 0; s < ns; s++) count[owner[s] < 0 ? threads : owner[s]]++;
        int[][] out = new int[threads + 1][];
        for (int t = 0; t <= threads; t++) out[t] = new int[count[t]];
        int[] fill = new int[threads + 1];
        for (int s = 0; s < ns; s++) {
            int t = owner[s] < 0 ? threads : owner[s];
            out[t][fill[t]++] = s;
        }
        return out;
    }
}
