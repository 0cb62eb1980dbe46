package org.facefit.param;

import java.util.Arrays;
import java.util.stream.IntStream;

/**
 * Sparse rows of one-ring weights {@code w_ij} of a triangle mesh, for the convex-combination
 * systems {@code Σ_j w_ij (u_i − u_j) = 0} of {@link Parameterizer}, {@link DirectMapper} and
 * {@link LocalReflattener} (the flattening of the FaceFit paper §4.3). What the weights are is the
 * subclass's {@link #computeRow}: {@link MeanValueWeights}, {@link ShapePreservingWeights},
 * {@link UniformWeights} (choose by {@link WeightKind#create}).
 *
 * <p>Rows are built only for the requested vertices; each row lists the neighbours (the other
 * corners of the vertex's triangles) in increasing id order. {@link #recompute(double[], int[])}
 * refreshes chosen rows after a deformation. Weights may be unnormalised; {@link #lambda} normalises.
 */
public abstract class OneRingWeights {
    private final int[] rowVertex;
    private final int[] rowOf;
    private final int[] start;
    private final int[] col;
    /** The weights, one per entry; written by {@link #computeRow}. */
    protected final double[] weight;
    private final int[] triStart, tris;
    /** #F by 3 triangles the rows were built over. */
    protected final int[] triangles;
    private final int[] cornerSlots;
    /** Rows per parallel block of {@link #recompute(double[], int[])}, and the count below which it stays on the calling thread. */
    private static final int ROW_BLOCK = 512, PARALLEL_MIN_ROWS = 2048;

    /**
     * Builds the pattern for the given row vertices over #F by 3 {@code triangles} (ids below {@code vertexCount}); subclasses then call
     * {@link #recomputeAll}.
     */
    protected OneRingWeights(int[] triangles, int vertexCount, int[] rows) {
        this.triangles = triangles;
        this.rowVertex = rows.clone();
        this.rowOf = new int[vertexCount];
        Arrays.fill(rowOf, -1);
        for (int r = 0; r < rows.length; r++) rowOf[rows[r]] = r;
        int[] cnt = new int[rows.length + 1];
        for (int t = 0; t < triangles.length / 3; t++) for (int c = 0; c < 3; c++) {
            int r = rowOf[triangles[3 * t + c]];
            if (r >= 0) cnt[r + 1]++;
        }
        for (int r = 0; r < rows.length; r++) cnt[r + 1] += cnt[r];
        triStart = cnt;
        tris = new int[cnt[rows.length]];
        int[] fill = Arrays.copyOf(cnt, rows.length);
        for (int t = 0; t < triangles.length / 3; t++) for (int c = 0; c < 3; c++) {
            int r = rowOf[triangles[3 * t + c]];
            if (r >= 0) tris[fill[r]++] = 3 * t + c;
        }
        // neighbours: the other corners of the row's triangles, sorted and unique
        start = new int[rows.length + 1];
        int[] buf = new int[64];
        int[] colTmp = new int[tris.length * 2];
        int w = 0;
        for (int r = 0; r < rows.length; r++) {
            int m = 0;
            for (int q = triStart[r]; q < triStart[r + 1]; q++) {
                int corner = tris[q], t = corner / 3, c = corner % 3;
                if (m + 2 > buf.length) buf = Arrays.copyOf(buf, 2 * buf.length);
                buf[m++] = triangles[3 * t + (c + 1) % 3];
                buf[m++] = triangles[3 * t + (c + 2) % 3];
            }
            Arrays.sort(buf, 0, m);
            start[r] = w;
            int last = -1;
            for (int k = 0; k < m; k++) if (buf[k] != last) { colTmp[w++] = buf[k]; last = buf[k]; }
        }
        start[rows.length] = w;
        col = Arrays.copyOf(colTmp, w);
        weight = new double[w];
        // per triangle entry the entries of its two other corners (no search per weight update)
        cornerSlots = new int[2 * tris.length];
        for (int r = 0; r < rows.length; r++) {
            for (int q = triStart[r]; q < triStart[r + 1]; q++) {
                int corner = tris[q], t = corner / 3, c = corner % 3;
                cornerSlots[2 * q] = slot(start[r], start[r + 1], triangles[3 * t + (c + 1) % 3]);
                cornerSlots[2 * q + 1] = slot(start[r], start[r + 1], triangles[3 * t + (c + 2) % 3]);
            }
        }
    }

    /** Which kind these weights are. */
    public abstract WeightKind kind();

    /**
     * Writes the weights of row r into {@code weight[rowStart(r) … rowStart(r+1))} from #V by 3
     * positions {@code p}. Row r's triangles are its corners {@link #corner(int)} for
     * {@code q ∈ [cornerStart(r), cornerStart(r+1))}.
     */
    protected abstract void computeRow(double[] p, int r);

    /**
     * Recomputes the rows of the given vertices (those without a row are ignored); many rows (a drag
     * step's deformed region at 50k vertices) in parallel blocks — rows are independent (each writes
     * its own entries), so the result does not depend on the split.
     */
    public void recompute(double[] positions, int[] vertices) {
        int n = vertices.length;
        if (n < PARALLEL_MIN_ROWS) {
            recompute(positions, vertices, 0, n);
            return;
        }
        int blocks = (n + ROW_BLOCK - 1) / ROW_BLOCK;
        IntStream.range(0, blocks).parallel().forEach(b -> recompute(positions, vertices, b * ROW_BLOCK, Math.min(n, (b + 1) * ROW_BLOCK)));
    }

    private void recompute(double[] positions, int[] vertices, int from, int to) {
        for (int i = from; i < to; i++) {
            int v = vertices[i];
            int r = v < rowOf.length ? rowOf[v] : -1;
            if (r >= 0) computeRow(positions, r);
        }
    }

    /** Recomputes all rows (in parallel blocks when there are many, as {@link #recompute(double[], int[])}). */
    public void recomputeAll(double[] positions) {
        int n = rowVertex.length;
        if (n < PARALLEL_MIN_ROWS) {
            for (int r = 0; r < n; r++) computeRow(positions, r);
            return;
        }
        int blocks = (n + ROW_BLOCK - 1) / ROW_BLOCK;
        IntStream.range(0, blocks).parallel().forEach(b -> {
            for (int r = b * ROW_BLOCK, e = Math.min(n, (b + 1) * ROW_BLOCK); r < e; r++) computeRow(positions, r);
        });
    }

    /**
     * Adds row r's mean value weights (Floater 2003, Eq. 5; see {@link MeanValueWeights}) into
     * {@code weight[s, e)}: per incident triangle (i, j, k) with angle α at v_i,
     * {@code tan(α/2)/‖v_j − v_i‖} to w_ij and {@code tan(α/2)/‖v_k − v_i‖} to w_ik.
     */
    final void addMeanValueRow(double[] p, int r, int s, int e) {
        int i = rowVertex[r];
        double xi = p[3 * i], yi = p[3 * i + 1], zi = p[3 * i + 2];
        for (int q = triStart[r]; q < triStart[r + 1]; q++) {
            int corner = tris[q], t = corner / 3, c = corner % 3;
            int j = triangles[3 * t + (c + 1) % 3], k = triangles[3 * t + (c + 2) % 3];
            double ax = p[3 * j] - xi, ay = p[3 * j + 1] - yi, az = p[3 * j + 2] - zi;
            double bx = p[3 * k] - xi, by = p[3 * k + 1] - yi, bz = p[3 * k + 2] - zi;
            double la = Math.sqrt(ax * ax + ay * ay + az * az), lb = Math.sqrt(bx * bx + by * by + bz * bz);
            double cx = ay * bz - az * by, cy = az * bx - ax * bz, cz = ax * by - ay * bx;
            double sin = Math.sqrt(cx * cx + cy * cy + cz * cz);
            double den = la * lb + ax * bx + ay * by + az * bz;
            if (la == 0 || lb == 0) throw new IllegalArgumentException("degenerate triangle " + t + ": repeated vertex position at " + i);
            double tanHalf = den > 0 ? sin / den : 1e12; // α = π only for a flat, folded-back triangle
            weight[cornerSlots[2 * q]] += tanHalf / la;
            weight[cornerSlots[2 * q + 1]] += tanHalf / lb;
        }
    }

    /** First corner index of row r's triangles. */
    protected final int cornerStart(int r) { return triStart[r]; }
    /** Corner {@code 3·t + c} (triangle t, corner c is the row's vertex) of the q-th triangle entry. */
    protected final int corner(int q) { return tris[q]; }

    /** The entry of neighbour j within row entries [s, e), or a negative number. */
    protected final int slot(int s, int e, int j) { return Arrays.binarySearch(col, s, e, j); }

    /** Number of rows. */
    public final int rowCount() { return rowVertex.length; }
    /** The vertex of row r. */
    public final int rowVertex(int r) { return rowVertex[r]; }
    /** The row of vertex v, or -1. */
    public final int rowOf(int v) { return v < rowOf.length ? rowOf[v] : -1; }
    /** Index of the first entry of row r; entries of r are {@code [rowStart(r), rowStart(r+1))}. */
    public final int rowStart(int r) { return start[r]; }
    /** The neighbour vertex of entry q. */
    public final int neighbor(int q) { return col[q]; }
    /** The (possibly unnormalised) weight w_ij of entry q. */
    public final double weight(int q) { return weight[q]; }

    /** The normalised weight λ_ij of entry q of row r. */
    public final double lambda(int r, int q) {
        double sum = 0;
        for (int k = start[r]; k < start[r + 1]; k++) sum += weight[k];
        return weight[q] / sum;
    }
}
