package org.facefit.tools;

import org.facefit.data.EmbeddedData;
import org.facefit.mapping.MappingSession;
import org.facefit.project.MappingOptions;
import org.facefit.project.Project;

/** Prints face and whole-head quality of the default project under every mapping option (for docs/mapping.md). */
public final class ParameterizationCompare {
    public static void main(String[] args) {
        for (boolean interp : new boolean[] {true, false}) {
            for (String kind : MappingOptions.PARAMETERIZATIONS) {
                for (MappingSession.Variant variant : MappingSession.Variant.values()) {
                    Project p = Project.defaultProject();
                    p.setMapping(new MappingOptions(kind, p.mapping().region(), interp));
                    MappingSession s = new MappingSession(p, EmbeddedData.genericHead(), 512, 512).variant(variant);
                    s.solve();
                    System.out.printf("%-16s interpolate=%-5s %-11s face: %s | head flips %d%n", kind, interp, variant, s.faceQuality().summary(), s.quality().flippedTriangles());
                }
            }
        }
    }
}
