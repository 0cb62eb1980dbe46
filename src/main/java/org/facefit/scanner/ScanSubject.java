package org.facefit.scanner;

import boofcv.struct.image.InterleavedU8;
import org.facefit.mesh.Mesh;

/**
 * The thing in a (simulated) scanner: a textured mesh placed in the scanner frame. The mesh's own
 * units are converted to mm ({@code unitMm} per unit: 100 for FaceFit's decimetre heads), its
 * bounding-box centre moved onto the scanner's axis, and an optional per-axis scale applied (a
 * wider or taller person than the generic head):
 * <pre>  p_scan = scale ∘ (unitMm · p − centre)</pre>
 * {@link #toScanner} applies that map, so a test knows where a head landmark lands in the scan.
 */
public final class ScanSubject {
    private final Mesh mesh;
    private final InterleavedU8 texture;
    private final double unitMm;
    private final double[] centre = new double[3];
    private final double[] scale;
    private final double[] positionsMm;
    private final double yMinMm;
    private final double yMaxMm;

    /**
     * @param unitMm mm per mesh unit (100 for decimetres)
     * @param scale  per-axis scale (x, y, z) applied after centring, or null for (1, 1, 1)
     */
    public ScanSubject(Mesh mesh, InterleavedU8 texture, double unitMm, double[] scale) {
        this.mesh = mesh;
        this.texture = texture;
        this.unitMm = unitMm;
        this.scale = scale == null ? new double[] {1, 1, 1} : scale.clone();
        double[] p = mesh.positions();
        double[] lo = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE},
                hi = {-Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i < p.length; i++) {
            lo[i % 3] = Math.min(lo[i % 3], p[i]);
            hi[i % 3] = Math.max(hi[i % 3], p[i]);
        }
        for (int a = 0; a < 3; a++) centre[a] = unitMm * (lo[a] + hi[a]) / 2;
        positionsMm = new double[p.length];
        double ymin = Double.MAX_VALUE, ymax = -Double.MAX_VALUE;
        for (int v = 0; v < p.length / 3; v++) {
            toScanner(p[3 * v], p[3 * v + 1], p[3 * v + 2], positionsMm, 3 * v);
            ymin = Math.min(ymin, positionsMm[3 * v + 1]);
            ymax = Math.max(ymax, positionsMm[3 * v + 1]);
        }
        double margin = 0.02 * (ymax - ymin);
        yMinMm = ymin - margin;
        yMaxMm = ymax + margin;
    }

    /** Maps a point in mesh units to the scanner frame (mm) into dest[off..off+2]. */
    public void toScanner(double x, double y, double z, double[] dest, int off) {
        dest[off] = scale[0] * (unitMm * x - centre[0]);
        dest[off + 1] = scale[1] * (unitMm * y - centre[1]);
        dest[off + 2] = scale[2] * (unitMm * z - centre[2]);
    }

    /** The scan-frame position (mm) of mesh vertex {@code v}. */
    public double[] vertexInScanner(int v) {
        return new double[] {positionsMm[3 * v], positionsMm[3 * v + 1], positionsMm[3 * v + 2]};
    }

    /** Renders the cylindrical scan of this subject. */
    public CylindricalScan render(int steps, int rows) {
        return CylinderRasterizer.render(positionsMm, mesh.triangles(), mesh.texCoords(), mesh.triangleTexCoords(),
                texture, steps, rows, yMinMm, yMaxMm);
    }

    public Mesh mesh() { return mesh; }
    public InterleavedU8 texture() { return texture; }
    public double yMinMm() { return yMinMm; }
    public double yMaxMm() { return yMaxMm; }
    public double unitMm() { return unitMm; }
    public double[] scale() { return scale.clone(); }
    public double[] centreMm() { return centre.clone(); }
}
