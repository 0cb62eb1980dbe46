package org.facefit.param.untangle;

import java.util.Arrays;
import java.util.function.BooleanSupplier;

/**
 * Makes a triangle mesh's UV map fold-free by moving only the free vertices near its folded
 * triangles: the foldover-free map method of Garanzha et al. 2021 ("Foldover-free maps in 50 lines of
 * code", ACM TOG 40(4), 2021): L-BFGS ({@link Lbfgs}) on the regularised energy
 * {@link FoldoverFreeEnergy} for a decreasing schedule of ε (the paper's update: ε is lowered as fast as the
 * last minimisation's relative energy decrease σ allows, {@code μ = (1−σ)·χ(D_min, ε)},
 * {@code ε = 2·sqrt(μ(μ − D_min))} while {@code D_min < μ}), until no triangle has det J ≤ 0 and the
 * energy settled. Pinned vertices (feature points, borders) never move.
 *
 * <p>Locality: the unknowns are the unpinned vertices within {@link Config#initialRings} rings of the bad
 * (flipped or degenerate) triangles; the energy runs over the triangles touching them, the rest of
 * the map is constant. When bad triangles remain, the zone is grown ({@link Config#ringGrowth}) around
 * them and the solve repeated from the current UVs, up to {@link Config#maxRounds} times. A map without
 * bad triangles is returned unchanged.
 *
 * <p>Calling order: 1. {@link #precompute} (adjacency, once per mesh topology and pin set),
 * 2. {@link #solve} for any UVs (in place; deterministic: equal inputs give equal outputs).
 */
public final class Untangler {
    /** A UV triangle is bad when its oriented area is at most this fraction of the mean |area|. */
    public static final double BAD_RELATIVE_AREA = 1e-8;
    /** ε steps without a gain of {@link #STALL_GAIN} (relative) in the smallest det that end a round while still folded. */
    public static final int STALL_STEPS = 4;
    /** See {@link #STALL_STEPS}. */
    public static final double STALL_GAIN = 0.05;
    /** The smallest ε of the schedule (the barrier limit). */
    static final double EPS_FINAL = 1e-10;
    /** Lower bound of σ with L-BFGS (the ε update's step never drops below 10 %). */
    static final double SIGMA_FLOOR = 0.1;
    /** L-BFGS history length. */
    public static final int HISTORY = 8;
    /** Smallest det J at which a Newton part counts as fold-free and is polished (not just &gt; 0: slivers). */
    static final double NEWTON_DONE_DET = 1e-3;

    /** Triangles of the mesh {@link Config#initialRings} was tuned on (the embedded head). */
    public static final int REFERENCE_TRIANGLES = 6388;
    /**
     * The defaults (docs/benchmarks/untangle.md): L-BFGS, 2 iterations per ε (the ε schedule's
     * frequent updates do the work), 12 rings (× the resolution factor), schedule settled at 1e-4.
     * A solve with other settings than {@link #LBFGS} that does not end fold-free is redone from its
     * input with {@link #LBFGS}.
     */
    public static final Config DEFAULT = new Config(12, 2, 6, 60, 2, 1e-7, 1e-4, 1000, Method.LBFGS, 8000, 0.9, 20, 2);

    /** L-BFGS with more work per ε: 6 rings, 30 iterations per ε, settled at 1e-5 (docs/benchmarks/untangle.md). */
    public static final Config LBFGS = DEFAULT.withInitialRings(6).withMaxInner(30).withInnerRelTol(1e-9).withSettled(1e-5);

    /** Projected Newton per ε ({@link ProjectedNewton}; parts over {@link Config#newtonMaxFree} free vertices use L-BFGS). */
    public static final Config NEWTON = DEFAULT.withMethod(Method.NEWTON);

    private final double[] positions;
    private final int[] tris;
    private final int vertexCount;
    private final boolean[] pinned;
    private BooleanSupplier stop = () -> false;
    private final UntangleZone zones;

    /**
     * Settings of {@link #solve} (immutable; start from {@link #DEFAULT}, {@link #LBFGS} or
     * {@link #NEWTON} and change single settings with the {@code with…} methods). The ε schedule
     * itself is Garanzha et al. 2021 §4 (σ, μ, ε update); the rest are this implementation's choices,
     * tuned in docs/benchmarks/untangle.md.
     *
     * @param initialRings rings of free vertices around the bad triangles in the first round (× the
     *                     {@linkplain #resolutionFactor() resolution factor}); 12 in {@link #DEFAULT}
     * @param ringGrowth   factor on the rings per further round (geometric, so the zone reaches the
     *                     needed size in a few rounds at any mesh resolution); 2
     * @param maxRounds    rounds of zone growth; 6
     * @param maxOuter     ε-schedule steps per round; 60
     * @param maxInner     L-BFGS iterations per ε (Newton steps with {@link Method#NEWTON}); 2 in
     *                     {@link #DEFAULT} (the schedule's frequent ε updates do the work), 30 in {@link #LBFGS}
     * @param innerRelTol  an L-BFGS run (a Newton run) stops when one step lowers the energy by less
     *                     than this (relative); 1e-7
     * @param settled      relative energy change between two ε steps that ends the schedule once
     *                     fold-free (Garanzha et al. 2021 use 1e-5); 1e-4
     * @param preconditionAbove parts of the zone with more free vertices than this run L-BFGS with the
     *                     reference stiffness as H0 ({@link FoldoverFreeEnergy#stiffnessPreconditioner})
     *                     instead of a scaled identity (whose iteration count grows with the part's
     *                     size); 1000. Under {@link Method#NEWTON} the fallback L-BFGS uses
     *                     {@link #LBFGS}'s value
     * @param method       the minimiser per ε: L-BFGS or projected Newton ({@link ProjectedNewton}); L-BFGS
     * @param newtonMaxFree with {@link Method#NEWTON}: parts with more free vertices than this use
     *                     L-BFGS (stiffness-preconditioned) instead: EJML's (non-supernodal) Cholesky of
     *                     a 2·n system costs more than the L-BFGS iterations it saves beyond that size; 8000
     * @param newtonSigmaFloor with Newton: lower bound of σ, the relative energy decrease per ε step
     *                     that sets how fast ε falls (Garanzha et al. 2021 §4: {@code μ = (1−σ)·χ(D_min, ε)});
     *                     each ε is solved nearly exactly, so ε may fall faster than with L-BFGS
     *                     ({@value #SIGMA_FLOOR}); 0.9
     * @param polishSteps  with Newton: steps at ε = {@value #EPS_FINAL} once a part is fold-free (min
     *                     det J &gt; {@value #NEWTON_DONE_DET}: the barrier pushes slivers open); 20
     * @param fallbackInner with {@link Method#NEWTON}: L-BFGS iterations per ε for the parts over
     *                     {@code newtonMaxFree}; 2
     */
    public record Config(int initialRings, int ringGrowth, int maxRounds, int maxOuter, int maxInner, double innerRelTol, double settled,
                         int preconditionAbove, Method method, int newtonMaxFree, double newtonSigmaFloor, int polishSteps,
                         int fallbackInner) {
        public Config {
            if (initialRings < 1 || ringGrowth < 1 || maxRounds < 1 || maxOuter < 1 || maxInner < 1 || !(innerRelTol >= 0) || !(settled > 0)
                    || method == null || newtonMaxFree < 0 || !(newtonSigmaFloor >= 0 && newtonSigmaFloor < 1) || polishSteps < 0
                    || fallbackInner < 1)
                throw new IllegalArgumentException(String.format(
                        "bad untangler settings: rings %d×%d, rounds %d, outer %d, inner %d, innerRelTol %g, settled %g, %s, "
                        + "newtonMaxFree %d, sigma floor %g, polish %d, fallback inner %d",
                        initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol, settled, method, newtonMaxFree,
                        newtonSigmaFloor, polishSteps, fallbackInner));
        }

        public Config withInitialRings(int v) { return new Config(v, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withRingGrowth(int v) { return new Config(initialRings, v, maxRounds, maxOuter, maxInner, innerRelTol, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withMaxRounds(int v) { return new Config(initialRings, ringGrowth, v, maxOuter, maxInner, innerRelTol, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withMaxOuter(int v) { return new Config(initialRings, ringGrowth, maxRounds, v, maxInner, innerRelTol, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withMaxInner(int v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, v, innerRelTol, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withInnerRelTol(double v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, v, settled,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withSettled(double v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol, v,
                preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withPreconditionAbove(int v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol,
                settled, v, method, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withMethod(Method v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol,
                settled, preconditionAbove, v, newtonMaxFree, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withNewtonMaxFree(int v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol,
                settled, preconditionAbove, method, v, newtonSigmaFloor, polishSteps, fallbackInner); }
        public Config withNewtonSigmaFloor(double v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner,
                innerRelTol, settled, preconditionAbove, method, newtonMaxFree, v, polishSteps, fallbackInner); }
        public Config withPolishSteps(int v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol,
                settled, preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, v, fallbackInner); }
        public Config withFallbackInner(int v) { return new Config(initialRings, ringGrowth, maxRounds, maxOuter, maxInner, innerRelTol,
                settled, preconditionAbove, method, newtonMaxFree, newtonSigmaFloor, polishSteps, v); }
    }

    /**
     * The ring counts scale with the mesh's resolution: a Loop subdivision halves the edges and
     * quadruples the triangles, so the same zone in mesh units has twice the rings:
     * {@code round(sqrt(#F / REFERENCE_TRIANGLES))}, at least 1.
     */
    int resolutionFactor() {
        return (int) Math.max(1, Math.round(Math.sqrt(tris.length / 3.0 / REFERENCE_TRIANGLES)));
    }

    /** Profiling counters (ms) since the last call, for tools. */
    public static String profile() {
        String r = String.format("assemble %.0f factor %.0f solve %.0f", ProjectedNewton.T_ASSEMBLE / 1e6, ProjectedNewton.T_FACTOR / 1e6,
                ProjectedNewton.T_SOLVE / 1e6);
        ProjectedNewton.T_ASSEMBLE = ProjectedNewton.T_FACTOR = ProjectedNewton.T_SOLVE = 0;
        return r;
    }

    /** The minimiser used for each ε of the schedule. */
    public enum Method { LBFGS, NEWTON }

    /** What a {@link #solve} did ({@code lbfgsIterations}: inner iterations, L-BFGS or Newton steps). */
    public record Result(int badBefore, int badAfter, int freeVertices, int zoneTriangles, int rounds,
                         int outerIterations, int lbfgsIterations, int evaluations, int pinnedBad) {
        public boolean foldFree() { return badAfter == 0; }
    }

    /**
     * Thrown by {@link #solve} when its stop condition ({@link #stopWhen}) turned true between two
     * optimiser steps; the UVs passed in are then partly untangled and should be dropped.
     */
    public static final class Stopped extends RuntimeException {
        Stopped() {
            super("untangle stopped", null, false, false);
        }
    }

    private Untangler(double[] positions, int[] tris, int vertexCount, boolean[] pinned) {
        this.positions = positions;
        this.tris = tris;
        this.vertexCount = vertexCount;
        this.pinned = pinned;
        this.zones = new UntangleZone(tris, vertexCount, pinned);
    }

    /**
     * @param positions #V by 3 mesh positions (the reference shapes; copied)
     * @param triangles #F by 3: the triangles that must end fold-free (copied)
     * @param pinned    per vertex: never moved (copied)
     */
    public static Untangler precompute(double[] positions, int[] triangles, boolean[] pinned) {
        int nv = positions.length / 3;
        if (pinned.length != nv) throw new IllegalArgumentException(pinned.length + " pin flags for " + nv + " vertices");
        return new Untangler(positions.clone(), triangles.clone(), nv, pinned.clone());
    }

    public int vertexCount() { return vertexCount; }

    /** Majority orientation of the UV triangles: +1 counter-clockwise, −1 clockwise. */
    public int orientation(double[] uv) {
        int pos = 0, f = tris.length / 3;
        for (int t = 0; t < f; t++) if (area(uv, t) > 0) pos++;
        return 2 * pos >= f ? 1 : -1;
    }

    private double area(double[] uv, int t) {
        int i = tris[3 * t], j = tris[3 * t + 1], k = tris[3 * t + 2];
        return ((uv[2 * j] - uv[2 * i]) * (uv[2 * k + 1] - uv[2 * i + 1]) - (uv[2 * k] - uv[2 * i]) * (uv[2 * j + 1] - uv[2 * i + 1])) / 2;
    }

    /** The bad triangles (oriented area ≤ {@link #BAD_RELATIVE_AREA} · mean |area|). */
    public boolean[] bad(double[] uv, int orientation) {
        int f = tris.length / 3;
        double mean = 0;
        for (int t = 0; t < f; t++) mean += Math.abs(area(uv, t)) / f;
        boolean[] b = new boolean[f];
        for (int t = 0; t < f; t++) b[t] = orientation * area(uv, t) <= BAD_RELATIVE_AREA * mean;
        return b;
    }

    /**
     * Untangles {@code uv} (#V by 2) in place: {@link #DEFAULT} on subdivided heads (resolution factor
     * ≥ 2: 51k vertices 54 s → 8 s), {@link #LBFGS} on the embedded head's resolution, where the fast
     * settings gained only 20 % and, with an added correspondence, stranded and needed the L-BFGS redo
     * (EditWindowTest 6 s → 40 s).
     */
    public Result solve(double[] uv) { return solve(uv, resolutionFactor() < 2 ? LBFGS : DEFAULT); }

    /**
     * Makes {@link #solve} consult {@code s} before every round and every ε step (a few L-BFGS
     * iterations: milliseconds even at 50k vertices) and throw {@link Stopped} once it is true — the
     * editor stops the untangle at the end of a drag when the operator presses again.
     */
    public Untangler stopWhen(BooleanSupplier s) {
        stop = s == null ? () -> false : s;
        return this;
    }

    private void checkStop() {
        if (stop.getAsBoolean()) throw new Stopped();
    }

    /** Untangles {@code uv} (#V by 2) in place with the given settings; see {@link #stopWhen}. */
    public Result solve(double[] uv, Config cfg) { return solve(uv, cfg, null); }

    /**
     * Like {@link #solve(double[])}, but the first round's zone also holds the free vertices within
     * {@code rings} rings ({@code × } the resolution factor) of the {@code region} vertices, folded or
     * not: the same energy ({@link FoldoverFreeEnergy}, Garanzha et al. 2021 eq. 2) is minimised there,
     * which opens the slivers a carried start leaves where the mesh changed shape. The rest of the map
     * is constant; later rounds (only while bad triangles remain) grow around the bad ones as usual.
     * No redo with other settings: a result that is not fold-free is the caller's to replace.
     */
    public Result relax(double[] uv, boolean[] region, int rings) {
        if (region.length != vertexCount)
            throw new IllegalArgumentException(region.length + " region flags for " + vertexCount + " vertices");
        boolean[] seed = new boolean[tris.length / 3];
        for (int t = 0; t < seed.length; t++) seed[t] = region[tris[3 * t]] || region[tris[3 * t + 1]] || region[tris[3 * t + 2]];
        Config cfg = resolutionFactor() < 2 ? LBFGS : DEFAULT;
        return solve(uv, cfg.withInitialRings(rings), seed);
    }

    private Result solve(double[] uv, Config cfg, boolean[] seed) {
        if (uv.length != 2 * vertexCount) throw new IllegalArgumentException(uv.length / 2 + " UVs for " + vertexCount + " vertices");
        int orient = orientation(uv);
        boolean[] bad = bad(uv, orient);
        int before = count(bad);
        double[] input = cfg.equals(LBFGS) || seed != null ? null : uv.clone();
        int rings = cfg.initialRings() * resolutionFactor(), rounds = 0, outer = 0, inner = 0, evals = 0, free = 0, zoneTris = 0;
        int now = before, badBeforeRound = before;
        boolean seeded = seed != null && count(seed) > 0;
        while ((now > 0 || seeded && rounds == 0) && rounds < cfg.maxRounds()) {
            checkStop();
            rounds++;
            int[] var = new int[vertexCount];
            boolean[] around = bad;
            if (seeded && rounds == 1) {
                around = bad.clone();
                for (int t = 0; t < around.length; t++) around[t] |= seed[t];
            }
            int[] zoneVerts = zones.zone(around, rings, var);
            if (zoneVerts.length == 0) break;
            // stalled: the zone cannot grow any more (pinned contours around it) and the last round on
            // it removed no bad triangle — further rounds repeat it (seconds at a wild correspondence)
            if (rounds > 1 && zoneVerts.length == free && now >= badBeforeRound) { rounds--; break; }
            badBeforeRound = now;
            free = zoneVerts.length;
            zoneTris = 0;
            // disjoint parts of the zone (mouth corners, eye corners, ears) are independent problems:
            // each converges at its own pace
            for (int[] part : zones.components(zoneVerts, var)) {
                int[] partVar = new int[vertexCount];
                Arrays.fill(partVar, -1);
                for (int k = 0; k < part.length; k++) partVar[part[k]] = k;
                int[] zt = zones.zoneTriangles(part);
                zoneTris += zt.length / 3;
                FoldoverFreeEnergy energy = new FoldoverFreeEnergy(positions, zt, partVar, uv, orient);
                double[] x = new double[2 * part.length];
                for (int k = 0; k < part.length; k++) { x[2 * k] = uv[2 * part[k]]; x[2 * k + 1] = uv[2 * part[k] + 1]; }
                int[] counts = EpsilonSchedule.run(energy, x, cfg, this::checkStop);
                outer += counts[0];
                inner += counts[1];
                evals += energy.evaluations();
                for (int k = 0; k < part.length; k++) { uv[2 * part[k]] = x[2 * k]; uv[2 * part[k] + 1] = x[2 * k + 1]; }
            }
            bad = bad(uv, orient);
            now = count(bad);
            rings *= cfg.ringGrowth();
        }
        if (now > 0 && input != null) {
            // a fast schedule stranded a part (stall exit each round): start again from the input
            // with the slower, more thorough L-BFGS schedule
            System.arraycopy(input, 0, uv, 0, uv.length);
            Result r = solve(uv, LBFGS);
            return new Result(before, r.badAfter(), r.freeVertices(), r.zoneTriangles(), rounds + r.rounds(), outer + r.outerIterations(),
                    inner + r.lbfgsIterations(), evals + r.evaluations(), r.pinnedBad());
        }
        int pinnedBad = 0;
        for (int t = 0; t < bad.length; t++) {
            if (bad[t] && pinned[tris[3 * t]] && pinned[tris[3 * t + 1]] && pinned[tris[3 * t + 2]]) pinnedBad++;
        }
        return new Result(before, now, free, zoneTris, rounds, outer, inner, evals, pinnedBad);
    }

    private static int count(boolean[] b) {
        int n = 0;
        for (boolean x : b) if (x) n++;
        return n;
    }
}
