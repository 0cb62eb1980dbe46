package org.facefit.ui.teach;

import org.facefit.project.Project;
import org.facefit.teach.TeachData;
import org.facefit.teach.TeachPipeline;

/** The default project's teaching data, computed once per test JVM (the mapping takes a second or two). */
public final class TeachFixture {
    private static TeachData data;

    private TeachFixture() { }

    public static synchronized TeachData defaultProject() throws Exception {
        if (data == null) data = TeachPipeline.compute(Project.defaultProject());
        return data;
    }
}
