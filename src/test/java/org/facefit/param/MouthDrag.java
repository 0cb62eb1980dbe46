package org.facefit.param;

import java.util.ArrayList;
import java.util.List;
import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Mesh;
import org.facefit.mesh.Subdivision;

/**
 * A realistic mouth-template drag on the embedded head, midpoint-subdivided {@code level} times
 * (shared by LocalReflattenerTest, ReflattenBenchmark and ReflattenError): the face region as in
 * ParamBenchmark (border on a circle, holes free), the mouth = the 38-vertex boundary loop of the
 * generic head (38·2^level after subdivision), the moved set = the region vertices within
 * {@link #RADIUS} of the mouth loop (a physical radius, so the count grows with the level), except
 * the region's outer border.
 * {@link #deform} is a smooth template-like deformation: mouth wider by {@code 12 s %}, lower lip
 * down and lips forward by {@code 0.3 s} cm, fading to zero at the radius.
 */
public final class MouthDrag {
    /** 1.5 cm in head units (decimetres). */
    public static final double RADIUS = 0.15;
    /** Texture sizes the flat-domain error is reported at (the flat domain is the unit square). */
    public static final int SMALL_TEXTURE = 512, LARGE_TEXTURE = 4096;

    public final Mesh mesh;
    public final MeshRegion face;
    public final int[] outer;
    public final double[] circle;
    public final int[] mouth;
    public final int[] moved;
    public final List<int[]> loops;
    public final List<int[]> controlsOnLoops;
    private final double[] falloff;
    private final double cx, cy;

    public MouthDrag(int level) {
        Mesh head = EmbeddedData.genericHead();
        mesh = Subdivision.midpoint(head, level);
        double[] p = mesh.positions();
        double minz = Double.POSITIVE_INFINITY, maxz = Double.NEGATIVE_INFINITY;
        for (int v = 0; v < mesh.vertexCount(); v++) { minz = Math.min(minz, p[3 * v + 2]); maxz = Math.max(maxz, p[3 * v + 2]); }
        double z0 = (minz + maxz) / 2;
        List<Integer> ts = new ArrayList<>();
        for (int t = 0; t < mesh.triangleCount(); t++) {
            boolean in = true;
            for (int c = 0; c < 3; c++) in &= p[3 * mesh.vertex(t, c) + 2] > z0 && p[3 * mesh.vertex(t, c) + 1] > TestMeshes.CHIN_Y;
            if (in) ts.add(t);
        }
        face = MeshRegion.of(mesh, ts.stream().mapToInt(Integer::intValue).toArray());
        outer = face.outerLoop(p);
        circle = BoundaryMapping.toCircle(p, outer, 0.5, 0.5, 0.5);
        int[] m = null;
        for (int[] l : face.boundaryLoops()) if (l.length == 38 << level) m = l;
        if (m == null) throw new IllegalStateException("no mouth loop of " + (38 << level) + " vertices");
        mouth = m;
        double sx = 0, sy = 0;
        for (int v : mouth) { sx += p[3 * v]; sy += p[3 * v + 1]; }
        cx = sx / mouth.length;
        cy = sy / mouth.length;
        falloff = new double[mesh.vertexCount()];
        List<Integer> mv = new ArrayList<>();
        // the face region of this benchmark is cut just below the chin, within the radius of the
        // mouth: its border (constrained to the circle) is held still, as a user's face contour would be
        boolean[] onOuter = new boolean[mesh.vertexCount()];
        for (int v : outer) onOuter[v] = true;
        for (int v : face.vertices()) {
            if (onOuter[v]) continue;
            double d = distanceToLoop(p, v);
            if (d < RADIUS) {
                double s = 1 - d / RADIUS;
                falloff[v] = s * s * (3 - 2 * s);
                mv.add(v);
            }
        }
        moved = mv.stream().mapToInt(Integer::intValue).toArray();
        loops = new ArrayList<>();
        loops.add(outer);
        for (int[] l : face.boundaryLoops()) if (l != outer) loops.add(l);
        controlsOnLoops = new ArrayList<>();
        for (int[] l : loops) {
            int step = Math.max(1, l.length / 16);
            int[] idx = new int[(l.length + step - 1) / step];
            for (int k = 0; k < idx.length; k++) idx[k] = step * k;
            controlsOnLoops.add(idx);
        }
    }

    private double distanceToLoop(double[] p, int v) {
        double best = Double.POSITIVE_INFINITY;
        for (int k = 0; k < mouth.length; k++) {
            int a = mouth[k], b = mouth[(k + 1) % mouth.length];
            double ex = p[3 * b] - p[3 * a], ey = p[3 * b + 1] - p[3 * a + 1], ez = p[3 * b + 2] - p[3 * a + 2];
            double qx = p[3 * v] - p[3 * a], qy = p[3 * v + 1] - p[3 * a + 1], qz = p[3 * v + 2] - p[3 * a + 2];
            double t = Math.max(0, Math.min(1, (qx * ex + qy * ey + qz * ez) / (ex * ex + ey * ey + ez * ez)));
            double dx = qx - t * ex, dy = qy - t * ey, dz = qz - t * ez;
            best = Math.min(best, Math.sqrt(dx * dx + dy * dy + dz * dz));
        }
        return best;
    }

    /** The rest positions deformed with strength s (s = 0: unchanged, s = 1: a strong drag). */
    public double[] deform(double s) {
        double[] p = mesh.positions().clone();
        for (int v : moved) {
            double f = falloff[v] * s;
            p[3 * v] += 0.12 * f * (p[3 * v] - cx);
            // lower lip down: weight rising smoothly from 0 (0.25 cm above the centre) to 1 (0.25 cm below)
            double g = Math.max(0, Math.min(1, (cy - p[3 * v + 1]) / 0.05 + 0.5));
            p[3 * v + 1] -= 0.03 * f * g * g * (3 - 2 * g);
            p[3 * v + 2] += 0.03 * f;
        }
        return p;
    }

    /** Texture control points as in BarycentricMapperTest: the frontal projection of the control vertices. */
    public double[] texturePoints() {
        double[] p = mesh.positions();
        int n = 0;
        for (int[] c : controlsOnLoops) n += c.length;
        double[] t = new double[2 * n];
        int k = 0;
        for (int l = 0; l < loops.size(); l++) for (int i : controlsOnLoops.get(l)) {
            int v = loops.get(l)[i];
            t[2 * k] = 0.5 + 0.4 * p[3 * v];
            t[2 * k + 1] = 0.5 + 0.4 * (p[3 * v + 1] - 7.2);
            k++;
        }
        return t;
    }

    /** Max UV distance between a and b over the face vertices (UV units; × texture size for pixels). */
    public double maxDifference(double[] a, double[] b) {
        double max = 0;
        for (int v : face.vertices()) max = Math.max(max, Math.hypot(a[2 * v] - b[2 * v], a[2 * v + 1] - b[2 * v + 1]));
        return max;
    }
}
