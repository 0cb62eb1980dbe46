package org.facefit.mapping;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.facefit.project.TemplateSettings;

/**
 * The templates saved in a project ({@code templates.<name>}: open flag and named parameters,
 * docs/project-format.md) applied to and stored from a {@link MappingSession} whose templates have
 * been fitted (FaceFit paper §4.4). A stored closed mouth is closed first
 * ({@link MappingSession#setTemplateOpen}), then its parameters are applied by name; parameters of
 * names the template does not have are ignored, and so is a closed flag on a template that has no
 * closed state (an eye).
 */
public final class ProjectTemplates {
    private ProjectTemplates() { }

    /**
     * Applies the project's stored template settings on top of the fit (drag steps, then one
     * {@link MappingSession#endDrag()}). Returns whether any template was changed.
     */
    public static boolean apply(MappingSession session) {
        boolean any = false;
        for (String name : session.templateNames()) {
            TemplateSettings stored = session.project().template(name).orElse(null);
            if (stored == null) continue;
            if (!stored.open() && session.isTemplateOpen(name) && session.template(name).canClose()) {
                session.setTemplateOpen(name, false);
                any = true;
            }
            if (stored.parameters().isEmpty()) continue;
            List<String> names = session.templateParameterNames(name);
            double[] p = session.templateParameters(name);
            for (Map.Entry<String, Double> e : stored.parameters().entrySet()) {
                int i = names.indexOf(e.getKey());
                if (i >= 0) p[i] = e.getValue();
            }
            session.setTemplateParameters(name, p);
            any = true;
        }
        if (any) session.endDrag();
        return any;
    }

    /** Writes a template's open state and current parameters (by name) into the session's project. */
    public static void store(MappingSession session, String name) {
        List<String> names = session.templateParameterNames(name);
        double[] p = session.templateParameters(name);
        Map<String, Double> values = new LinkedHashMap<>();
        for (int i = 0; i < names.size(); i++) values.put(names.get(i), p[i]);
        session.project().setTemplate(name, new TemplateSettings(session.isTemplateOpen(name), values));
    }

    /**
     * Whether a template differs from its fit by more than {@code tolerance} in any parameter, or is
     * closed (the fit is always open): the user has changed it.
     */
    public static boolean changedFromFit(MappingSession session, String name, double tolerance) {
        if (!session.isTemplateOpen(name)) return true;
        double[] p = session.templateParameters(name), f = session.fittedTemplateParameters(name);
        for (int i = 0; i < p.length; i++) if (Math.abs(p[i] - f[i]) > tolerance) return true;
        return false;
    }
}
