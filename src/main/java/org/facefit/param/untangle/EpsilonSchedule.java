package org.facefit.param.untangle;

import java.util.logging.Level;
import java.util.logging.Logger;

/**
 * The ε schedule of Garanzha et al. 2021 §4 on one connected part of the zone: minimise
 * {@link FoldoverFreeEnergy} at ε (L-BFGS or projected Newton), then lower ε by the achieved relative
 * decrease σ, {@code μ = (1−σ)·χ(D_min, ε)}, {@code ε = 2·sqrt(μ(μ − D_min))} while {@code D_min < μ}.
 * The constants are {@link Untangler}'s.
 */
final class EpsilonSchedule {
    /** The ε schedule's progress per step at level FINE (java.util.logging; off by default). */
    private static final Logger LOG = Logger.getLogger(Untangler.class.getName());

    private EpsilonSchedule() {
    }

    /** The ε schedule of the paper: returns {outer steps, L-BFGS iterations}. */
    static int[] run(FoldoverFreeEnergy energy, double[] x, Untangler.Config cfg, Runnable checkStop) {
        boolean newton = cfg.method() == Untangler.Method.NEWTON && x.length / 2 <= cfg.newtonMaxFree();
        Lbfgs opt = newton ? null : new Lbfgs(x.length, Untangler.HISTORY);
        ProjectedNewton pn = newton ? new ProjectedNewton(energy, x.length / 2) : null;
        if (!newton && x.length / 2 > (cfg.method() == Untangler.Method.LBFGS ? cfg : Untangler.LBFGS).preconditionAbove())
            opt.preconditioner(energy.stiffnessPreconditioner(x.length / 2));
        double minDet = energy.minDet(x);
        double eps = Math.sqrt(1e-16 + 0.04 * Math.min(minDet, 0) * Math.min(minDet, 0));
        energy.epsilon(eps);
        int outer = 0, inner = 0, stalled = 0;
        double best = minDet;
        for (; outer < cfg.maxOuter(); ) {
            checkStop.run();
            outer++;
            double ePrev = energy.value(x);
            double e;
            if (newton) {
                ProjectedNewton.Result r = pn.minimize(x, cfg.maxInner(), cfg.innerRelTol());
                inner += r.iterations();
                e = r.value();
            } else {
                // L-BFGS (also the fallback of big parts under NEWTON: then few iterations per ε —
                // the schedule's frequent ε updates did better than converging each ε)
                int it = cfg.method() == Untangler.Method.LBFGS ? cfg.maxInner() : cfg.fallbackInner();
                Lbfgs.Result r = opt.minimize(energy, x, it, 0, cfg.innerRelTol());
                inner += r.iterations();
                e = r.value();
            }
            // σ: the relative decrease this minimisation achieved at the current ε
            double sigma = Math.max(1 - e / ePrev, newton ? cfg.newtonSigmaFloor() : Untangler.SIGMA_FLOOR);
            minDet = energy.minDet(x);
            if (LOG.isLoggable(Level.FINE)) {
                LOG.fine(String.format("part %d: eps %.3g e %.6g sigma %.3g minDet %.3g inner %d", x.length / 2, eps, e,
                        sigma, minDet, inner));
            }
            double mu = (1 - sigma) * FoldoverFreeEnergy.chi(minDet, eps);
            if (minDet > 0 && Math.abs(ePrev - e) / e < cfg.settled()) break;
            if (newton && minDet > Untangler.NEWTON_DONE_DET) {
                // fold-free: polish at the barrier's ε (up to polishSteps Newton steps: the barrier
                // pushes slivers open), then done — fold-free and smooth is the goal, not the
                // schedule's exact end point
                energy.epsilon(Untangler.EPS_FINAL);
                ProjectedNewton.Result r = pn.minimize(x, cfg.polishSteps(), cfg.innerRelTol());
                inner += r.iterations();
                outer++;
                break;
            }
            // still folded and no progress: the zone is too tight (pinned vertices around it), give
            // up on it; the next round grows it
            if (minDet <= 0) {
                if (minDet > best + Untangler.STALL_GAIN * Math.abs(best)) { best = minDet; stalled = 0; }
                else if (++stalled >= Untangler.STALL_STEPS) break;
            }
            eps = minDet < mu ? 2 * Math.sqrt(mu * (mu - minDet)) : Untangler.EPS_FINAL;
            energy.epsilon(eps);
        }
        return new int[] {outer, inner};
    }
}
