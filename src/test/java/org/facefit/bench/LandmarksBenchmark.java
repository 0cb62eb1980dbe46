package org.facefit.bench;

import boofcv.struct.image.InterleavedU8;
import java.io.IOException;
import java.io.InputStream;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.facefit.data.EmbeddedData;
import org.facefit.image.Rgba;
import org.facefit.image.io.ImageFiles;
import org.facefit.landmarks.FaceModels;
import org.facefit.landmarks.PhotoLandmarker;
import org.facefit.landmarks.PointSuggester;
import org.facefit.landmarks.SuggestedPoint;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * Suggested points for a photo with the models loaded ({@code suggest}: detection, both passes,
 * landmarks twice, irises, the 58 points) and loading the three models ({@code load}).
 * {@code photo}: {@code biden} = the second portrait, 970 × 2204 (2.1 Mpixel, face 14 % of the frame:
 * the closer pass runs); {@code astronaut2x} = the embedded portrait upscaled to 1024² (1.0 Mpixel).
 * {@code threads} and {@code spinning}: the sessions' options ({@code -p threads=1,2 -p spinning=false,true}).
 * Run: {@code ./bench LandmarksBenchmark -f 1 -wi 3 -i 5 -w 1 -r 1}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
public class LandmarksBenchmark {
    @Param({"biden", "astronaut2x"})
    public String photo;
    /** Intra-op threads per session (FaceModels.DEFAULT_THREADS = 1). */
    @Param({"1"})
    public int threads;
    /** ONNX Runtime's worker threads busy-wait between operators. */
    @Param({"false"})
    public boolean spinning;

    private InterleavedU8 image;
    private FaceModels models;
    private PhotoLandmarker landmarker;
    private PointSuggester suggester;

    @Setup
    public void setup() throws IOException {
        if (photo.equals("biden")) {
            image = read("/org/facefit/landmarks/biden_whitehouse_pd.jpg");
        } else {
            InterleavedU8 a = read(EmbeddedData.PHOTO_PNG);
            image = Rgba.create(2 * a.width, 2 * a.height);
            for (int y = 0; y < image.height; y++) {
                for (int x = 0; x < image.width; x++) Rgba.set(image, x, y, Rgba.sample(a, (x + 0.5) / 2 - 0.5, (y + 0.5) / 2 - 0.5));
            }
        }
        models = FaceModels.load(threads, spinning);
        landmarker = new PhotoLandmarker(models);
        suggester = PointSuggester.embedded();
    }

    private static InterleavedU8 read(String resource) throws IOException {
        try (InputStream in = EmbeddedData.open(resource)) {
            return ImageFiles.read(in, resource);
        }
    }

    @TearDown
    public void close() { models.close(); }

    @Benchmark
    public List<SuggestedPoint> suggest() {
        return suggester.suggest(landmarker.landmarks(image).require());
    }

    @Benchmark
    public int load() {
        try (FaceModels m = FaceModels.load(threads, spinning)) {
            return m.hashCode();
        }
    }
}
