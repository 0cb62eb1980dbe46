package org.facefit.scanner;

/**
 * Faults the {@link ScannerSimulator} injects into what it sends, for tests and classroom demos.
 * Parsed from a spec such as {@code drop:0.01,crc:0.02,garbage:0.01,stall@12,stallms:2000,disconnect@40,seed:7}:
 * <ul>
 *   <li>{@code drop:P} — each frame loses one random byte with probability P;</li>
 *   <li>{@code crc:P} — each frame gets a corrupted CRC with probability P;</li>
 *   <li>{@code garbage:P} — random bytes (1–16) are sent before a frame with probability P;</li>
 *   <li>{@code stall@K} — the arm stops for {@code stallms} ms (default 1500) before step K, once;</li>
 *   <li>{@code disconnect@K} — the simulator closes its port before step K of the first turn;</li>
 *   <li>{@code seed:S} — the random seed (default 1), so a run is repeatable.</li>
 * </ul>
 */
public record FaultPlan(double dropRate, double crcRate, double garbageRate, int stallAtStep, int stallMs,
                        int disconnectAtStep, long seed) {
    public static final FaultPlan NONE = new FaultPlan(0, 0, 0, -1, 1500, -1, 1);

    /** Parses a spec (see the class comment); throws IllegalArgumentException naming the bad item. */
    public static FaultPlan parse(String spec) {
        FaultPlan f = NONE;
        if (spec == null || spec.isBlank()) return f;
        double drop = 0, crc = 0, garbage = 0;
        int stall = -1, stallMs = 1500, disconnect = -1;
        long seed = 1;
        for (String item : spec.split(",")) {
            String it = item.trim();
            try {
                if (it.startsWith("drop:")) drop = rate(it.substring(5));
                else if (it.startsWith("crc:")) crc = rate(it.substring(4));
                else if (it.startsWith("garbage:")) garbage = rate(it.substring(8));
                else if (it.startsWith("stall@")) stall = Integer.parseInt(it.substring(6));
                else if (it.startsWith("stallms:")) stallMs = Integer.parseInt(it.substring(8));
                else if (it.startsWith("disconnect@")) disconnect = Integer.parseInt(it.substring(11));
                else if (it.startsWith("seed:")) seed = Long.parseLong(it.substring(5));
                else throw new IllegalArgumentException("unknown fault '" + it
                        + "' (drop:P, crc:P, garbage:P, stall@K, stallms:MS, disconnect@K, seed:S)");
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("bad number in fault '" + it + "'");
            }
        }
        return new FaultPlan(drop, crc, garbage, stall, stallMs, disconnect, seed);
    }

    private static double rate(String s) {
        double r = Double.parseDouble(s);
        if (!(r >= 0 && r <= 1)) throw new IllegalArgumentException("fault rate must be in [0, 1], got " + s);
        return r;
    }
}
