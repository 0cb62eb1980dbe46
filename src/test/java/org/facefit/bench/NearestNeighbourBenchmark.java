package org.facefit.bench;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.ddogleg.nn.FactoryNearestNeighbor;
import org.ddogleg.nn.NearestNeighbor;
import org.ddogleg.nn.NnData;
import org.ddogleg.nn.alg.distance.KdTreeEuclideanSq_F64;
import org.facefit.data.EmbeddedData;
import org.facefit.fit.KdTree;
import org.facefit.mesh.Mesh;
import org.facefit.scanner.ScanSubject;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

/**
 * The nearest-neighbour search of ICP ({@code fit.Icp}) two ways: FaceFit's {@link KdTree} (flat
 * arrays, median splits on the widest axis) against DDogleg's k-d tree
 * ({@link FactoryNearestNeighbor#kdtree}, the one BoofCV uses). The use: the target is a 240 × 96
 * scan of the head (the points {@code fit-scan} aligns to), built once per ICP; one iteration queries
 * every head vertex (3260). Both searches are exact. Figures in docs/benchmarks/scanner.md
 * (2026-12-22, loaded machine): build 13.3 ms own against 20.2 ms DDogleg, query 2.9 ms against
 * 4.4 ms, so ICP keeps {@link KdTree}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class NearestNeighbourBenchmark {
    private double[] target;
    private double[] queries;
    private KdTree own;
    private NearestNeighbor.Search<double[]> ddogleg;
    private List<double[]> targetList;

    @Setup
    public void setup() {
        Mesh head = EmbeddedData.genericHead();
        ScanSubject subject = new ScanSubject(head, null, 100, new double[] {1.05, 0.97, 1.02});
        target = subject.render(240, 96).points(null);
        // the head's vertices in the scanner frame, as the unscaled start of ICP places them
        ScanSubject start = new ScanSubject(head, null, 100, new double[] {1, 1, 1});
        double[] p = head.positions();
        queries = new double[p.length];
        for (int v = 0; v < p.length / 3; v++) start.toScanner(p[3 * v], p[3 * v + 1], p[3 * v + 2], queries, 3 * v);
        own = new KdTree(target);
        targetList = new ArrayList<>();
        for (int i = 0; i < target.length; i += 3) targetList.add(new double[] {target[i], target[i + 1], target[i + 2]});
        ddogleg = ddogleg(targetList);
    }

    private static NearestNeighbor.Search<double[]> ddogleg(List<double[]> points) {
        NearestNeighbor<double[]> nn = FactoryNearestNeighbor.kdtree(new KdTreeEuclideanSq_F64(3));
        nn.setPoints(points, false);
        return nn.createSearch();
    }

    /** Building FaceFit's tree over the scan. */
    @Benchmark
    public KdTree buildOwn() {
        return new KdTree(target);
    }

    /** Building DDogleg's tree over the same points (already as double[3] each). */
    @Benchmark
    public NearestNeighbor.Search<double[]> buildDdogleg() {
        return ddogleg(targetList);
    }

    /** One ICP iteration's matching with FaceFit's tree. */
    @Benchmark
    public double queryOwn() {
        double[] d2 = new double[1];
        double sum = 0;
        for (int i = 0; i < queries.length; i += 3) {
            own.nearest(queries[i], queries[i + 1], queries[i + 2], d2);
            sum += d2[0];
        }
        return sum;
    }

    /** One ICP iteration's matching with DDogleg's tree. */
    @Benchmark
    public double queryDdogleg() {
        double[] q = new double[3];
        NnData<double[]> r = new NnData<>();
        double sum = 0;
        for (int i = 0; i < queries.length; i += 3) {
            q[0] = queries[i];
            q[1] = queries[i + 1];
            q[2] = queries[i + 2];
            ddogleg.findNearest(q, -1, r);
            sum += r.distance;
        }
        return sum;
    }
}
