package org.facefit.mapping;

import java.util.function.BooleanSupplier;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.project.Project;

/**
 * A throwaway template drag on a private session of the embedded head (3,260 vertices), so that the
 * JIT has compiled the drag step's code — deform, re-flatten window, mean-value rows, remap, and the
 * untangle at release — before the operator's first drag. Without it the first drag of a 51k head
 * shares the processor with the optimising compiler for its whole length (measured: the compiler
 * thread at 50–90 % of a core through a 4-second drag on 2 cores, docs/benchmarks/ui-edit.md), and its
 * steps take 2–3× longer than later ones. The compiled code does not depend on the mesh's size, so the
 * small head warms the paths of every head.
 *
 * <p>Costs 1–3 s of one core, once per process; meant for an idle background thread after the window
 * shows. Touches nothing shared: the session, its mesh and its project are its own. It brings the drag
 * code to the profiled C1 tier and part of it to C2 (the 3k head's steps are too short for every hot
 * loop to reach C2; a Loop-subdivided warm-up head would, at 6.5 s of processor): measured on the 51k
 * head's first 32 steps without rendering, 16.8 ms per step on average after it against 24.9 ms
 * without (first step 40 against 123 ms).
 */
public final class DragWarmup {
    /** Drag steps of the throwaway drag (the mouth template's parameters swept out and back). */
    static final int STEPS = 240;
    /** Relative change of the curve's parameters at the sweep's far end. */
    static final double SWEEP = 0.08;

    private DragWarmup() {
    }

    /**
     * Runs the warm-up: builds and maps a session of the embedded head, drags the mouth template
     * {@link #STEPS} steps (length × (1 + t), the other parameters + 0.1·t, t up to {@link #SWEEP}) and
     * releases it. Stops early (between steps) when {@code stop} turns true.
     *
     * @return the drag steps run
     */
    public static int run(BooleanSupplier stop) {
        Mesh head = EmbeddedData.genericHead();
        MappingSession s = new MappingSession(Project.defaultProject(), head, 512, 512);
        if (stop.getAsBoolean()) return 0;
        s.solve();
        s.fitTemplates();
        s.prepareDrag(MappingSession.MOUTH);
        double[] a = s.templateParameters(MappingSession.MOUTH);
        int done = 0;
        for (int i = 1; i <= STEPS && !stop.getAsBoolean(); i++) {
            int k = i % 40;
            double t = SWEEP * (k <= 20 ? k : 40 - k) / 20.0;
            double[] p = a.clone();
            p[0] = a[0] * (1 + t);
            for (int j = 1; j < p.length; j++) p[j] = a[j] + 0.1 * t;
            s.setTemplateParameters(MappingSession.MOUTH, p);
            done++;
        }
        if (!stop.getAsBoolean()) s.endDrag();
        return done;
    }
}
