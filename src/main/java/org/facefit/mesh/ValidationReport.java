package org.facefit.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.Optional;

/**
 * What {@link MeshValidation} found in a mesh: facts (counts, boundary loops, components) and
 * problems, each with a count and the first few element ids. Immutable.
 */
public final class ValidationReport {
    /** How many element ids a problem keeps. */
    public static final int MAX_IDS = 8;

    /** The kinds of problem, each about vertices, edges or triangles. */
    public enum Kind {
        NON_FINITE_COORDINATES("vertex with NaN/Inf coordinates", "vertices with NaN/Inf coordinates", "vertex"),
        ABSURD_COORDINATES("vertex with a coordinate beyond ±" + MeshValidation.MAX_COORDINATE + " (arithmetic on it overflows)",
                "vertices with a coordinate beyond ±" + MeshValidation.MAX_COORDINATE + " (arithmetic on them overflows)", "vertex"),
        NON_MANIFOLD_EDGES("non-manifold edge (more than 2 triangles)", "non-manifold edges (more than 2 triangles)", "edge"),
        NON_MANIFOLD_VERTICES("non-manifold vertex (bow-tie: more than one fan)",
                "non-manifold vertices (bow-tie: more than one fan)", "vertex"),
        UNREFERENCED_VERTICES("unreferenced vertex", "unreferenced vertices", "vertex"),
        DEGENERATE_TRIANGLES("degenerate triangle (repeated vertex index)", "degenerate triangles (repeated vertex index)", "triangle"),
        ZERO_AREA_TRIANGLES("zero-area triangle", "zero-area triangles", "triangle"),
        DUPLICATE_TRIANGLES("duplicate triangle (same vertices as an earlier one)",
                "duplicate triangles (same vertices as an earlier one)", "triangle"),
        INCONSISTENT_ORIENTATION("edge traversed the same way by both its triangles (inconsistent orientation)",
                "edges traversed the same way by both their triangles (inconsistent orientation)", "edge");

        private final String one, many, element;

        Kind(String one, String many, String element) {
            this.one = one;
            this.many = many;
            this.element = element;
        }

        /** What the ids of this kind refer to: "vertex", "edge" or "triangle". */
        public String element() { return element; }

        String describe(int count) { return count == 1 ? one : many; }
    }

    /** One kind of problem: how many, and the smallest few ids (at most {@link #MAX_IDS}). */
    public record Problem(Kind kind, int count, int[] firstIds) {
        public Problem {
            firstIds = firstIds.clone();
        }

        @Override
        public int[] firstIds() { return firstIds.clone(); }

        /** E.g. "2 non-manifold edges (more than 2 triangles): edges 5, 9". */
        public String describe() {
            StringBuilder sb = new StringBuilder().append(count).append(' ').append(kind.describe(count)).append(": ");
            sb.append(count == 1 ? kind.element() : kind.element().equals("vertex") ? "vertices" : kind.element() + "s").append(' ');
            for (int i = 0; i < firstIds.length; i++) sb.append(i > 0 ? ", " : "").append(firstIds[i]);
            if (count > firstIds.length) sb.append(", …");
            return sb.toString();
        }
    }

    private final int vertexCount, triangleCount, edgeCount, componentCount;
    private final int[] boundaryLoopLengths;
    private final List<Problem> problems;
    private final double relativeAreaTolerance;

    ValidationReport(int vertexCount, int triangleCount, int edgeCount, int componentCount, int[] boundaryLoopLengths,
                     List<Problem> problems, double relativeAreaTolerance) {
        this.vertexCount = vertexCount;
        this.triangleCount = triangleCount;
        this.edgeCount = edgeCount;
        this.componentCount = componentCount;
        this.boundaryLoopLengths = boundaryLoopLengths.clone();
        this.problems = Collections.unmodifiableList(new ArrayList<>(problems));
        this.relativeAreaTolerance = relativeAreaTolerance;
    }

    public int vertexCount() { return vertexCount; }
    public int triangleCount() { return triangleCount; }
    public int edgeCount() { return edgeCount; }
    /** Components of triangles joined across edges. */
    public int componentCount() { return componentCount; }
    public int boundaryLoopCount() { return boundaryLoopLengths.length; }
    /** Vertex counts of the boundary loops, longest first. */
    public int[] boundaryLoopLengths() { return boundaryLoopLengths.clone(); }
    /** The problems found (only kinds with a non-zero count), in {@link Kind} order. */
    public List<Problem> problems() { return problems; }
    /** The tolerance used for zero-area triangles, relative to the squared bounding-box diagonal. */
    public double relativeAreaTolerance() { return relativeAreaTolerance; }
    /** Whether no problem was found. */
    public boolean isClean() { return problems.isEmpty(); }

    public Optional<Problem> problem(Kind kind) {
        return problems.stream().filter(p -> p.kind() == kind).findFirst();
    }

    /** How many problems of a kind were found (0 if none). */
    public int count(Kind kind) {
        return problem(kind).map(Problem::count).orElse(0);
    }

    /** Human-readable, several lines, ending with a newline. */
    public String summary() {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "%d vertices, %d triangles, %d edges%n", vertexCount, triangleCount, edgeCount));
        sb.append(boundaryLoopLengths.length).append(boundaryLoopLengths.length == 1 ? " boundary loop" : " boundary loops");
        if (boundaryLoopLengths.length > 0) sb.append(" (lengths ")
                .append(Arrays.toString(boundaryLoopLengths).replaceAll("[\\[\\]]", "")).append(')');
        sb.append(String.format("%n"));
        sb.append(componentCount).append(componentCount == 1 ? " component" : " components").append(String.format("%n"));
        if (problems.isEmpty()) {
            sb.append(String.format("no problems found%n"));
        } else {
            sb.append(problems.size()).append(problems.size() == 1 ? " kind of problem found:" : " kinds of problem found:")
                    .append(String.format("%n"));
            for (Problem p : problems) sb.append("  ").append(p.describe()).append(String.format("%n"));
        }
        return sb.toString();
    }

    @Override
    public String toString() {
        return summary();
    }
}
