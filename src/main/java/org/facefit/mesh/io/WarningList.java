package org.facefit.mesh.io;

import java.util.ArrayList;
import java.util.List;

/** Collects warnings up to a limit and then counts the rest. */
final class WarningList {
    private final int max;
    private final List<String> list = new ArrayList<>();
    private int dropped;

    WarningList(int max) {
        this.max = max;
    }

    void add(String w) {
        if (list.size() < max) list.add(w);
        else dropped++;
    }

    void addAll(List<String> ws) {
        for (String w : ws) add(w);
    }

    List<String> list() {
        List<String> l = new ArrayList<>(list);
        if (dropped > 0) l.add("… and " + dropped + " more warnings");
        return l;
    }
}
