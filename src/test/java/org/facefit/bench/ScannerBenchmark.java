package org.facefit.bench;

import org.facefit.data.EmbeddedData;
import org.facefit.fit.HeadScanFit;
import org.facefit.fit.Icp;
import org.facefit.mesh.Mesh;
import org.facefit.scanner.CylindricalScan;
import org.facefit.scanner.Frame;
import org.facefit.scanner.DecodeError;
import org.facefit.scanner.FrameCodec;
import org.facefit.scanner.FrameDecoder;
import org.facefit.scanner.FrameType;
import org.facefit.scanner.ScanSubject;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

import java.io.ByteArrayOutputStream;
import java.util.concurrent.TimeUnit;

/** Scanner and fit costs: decoding a whole 360 × 256 scan, rendering it from the head, fitting the head. */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class ScannerBenchmark {
    private byte[] wire;
    private ScanSubject subject;
    private Mesh head;
    private double[] points;

    @Setup
    public void setup() {
        head = EmbeddedData.genericHead();
        subject = new ScanSubject(head, null, 100, new double[] {1.05, 0.97, 1.02});
        CylindricalScan scan = subject.render(360, 256);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        int seq = 0;
        for (int s = 0; s < 360; s++) {
            out.writeBytes(FrameCodec.encode(FrameType.RANGE_PROFILE, seq++, scan.profile(s).encode()));
            out.writeBytes(FrameCodec.encode(FrameType.TEXTURE_STRIP, seq++, scan.strip(s).encode()));
        }
        wire = out.toByteArray();
        points = subject.render(240, 96).points(null);
    }

    /** Decode ~480 kB of frames (a 360 × 256 scan) fed in 4 kB chunks. */
    @Benchmark
    public long decodeScan360x256() {
        long[] n = new long[1];
        FrameDecoder d = new FrameDecoder(new FrameDecoder.Listener() {
            @Override
            public void onFrame(Frame frame) {
                n[0] += frame.payload().length;
            }

            @Override
            public void onError(DecodeError error) {
            }
        });
        for (int off = 0; off < wire.length; off += 4096) d.feed(wire, off, Math.min(4096, wire.length - off));
        return n[0];
    }

    /** Cylinder-space rasterisation of the 6388-triangle head into 360 × 256. */
    @Benchmark
    public CylindricalScan renderHead360x256() {
        return subject.render(360, 256);
    }

    /** Bounding-box start + similarity ICP + anisotropic ICP, head (3260 vertices) to a 240 × 96 scan. */
    @Benchmark
    public HeadScanFit.Result fitHeadAnisotropic() {
        return HeadScanFit.fit(head, points, null, true, Icp.Config.DEFAULT, 100);
    }
}
