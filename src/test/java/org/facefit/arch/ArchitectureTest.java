package org.facefit.arch;

import static com.tngtech.archunit.base.DescribedPredicate.not;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAnyPackage;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.classes;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/**
 * The dependency rules of FaceFit's packages:
 * <ul>
 *   <li>the core (geometry, numerics, mapping, the document, the teaching data) never touches AWT,
 *       Swing or LWJGL, so that it runs and is tested without a display or a GPU; the image file
 *       adapter ({@link #IMAGE_ADAPTER_PACKAGE}) may use {@code java.awt.image} and {@code javax.imageio}
 *       and nothing else of AWT;</li>
 *   <li>the core never reaches into the application (render, ui, cli, launch);</li>
 *   <li>the command line (cli) and the desktop application (ui) do not see each other: only the
 *       launcher (package {@code launch}) composes them;</li>
 *   <li>no cycle between packages.</li>
 * </ul>
 */
class ArchitectureTest {
    static final String[] CORE = {
        "org.facefit.mesh..", "org.facefit.curve..", "org.facefit.template..", "org.facefit.param..",
        "org.facefit.deform..", "org.facefit.linalg..", "org.facefit.correspond..", "org.facefit.project..",
        "org.facefit.scanner..", "org.facefit.fit..", "org.facefit.data..", "org.facefit.quality..",
        "org.facefit.files..", "org.facefit.mapping..", "org.facefit.texture..",
        "org.facefit.teach..", "org.facefit.settings..", "org.facefit.image..", "org.facefit.facespace..",
        "org.facefit.anthropometry..", "org.facefit.craft..", "org.facefit.landmarks..", "org.facefit.paint.."
    };

    /**
     * The core's image file adapter: it reads and writes image files through {@code javax.imageio}
     * and so meets {@code java.awt.image.BufferedImage}, and nothing else of AWT.
     */
    static final String IMAGE_ADAPTER_PACKAGE = "org.facefit.image.io..";

    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("org.facefit");

    @Test
    void coreIsFreeOfDisplayAndGl() {
        noClasses().that().resideInAnyPackage(CORE)
                .and().resideOutsideOfPackage(IMAGE_ADAPTER_PACKAGE)
                .should().dependOnClassesThat().resideInAnyPackage("java.awt..", "javax.swing..", "org.lwjgl..", "org.lwjglx..")
                .because("the core must run without a display (DEVELOPERS.md, Standards: Code)")
                .allowEmptyShould(true)
                .check(CLASSES);
    }

    @Test
    void imageAdaptersUseOnlyImagesOfAwt() {
        noClasses().that().resideInAPackage(IMAGE_ADAPTER_PACKAGE)
                .should().dependOnClassesThat(resideInAnyPackage("java.awt..", "javax.swing..", "org.lwjgl..", "org.lwjglx..")
                        .and(not(resideInAnyPackage("java.awt.image.."))))
                .because("image files pass through one adapter that meets AWT only as BufferedImage and ImageIO")
                .allowEmptyShould(true)
                .check(CLASSES);
    }

    @Test
    void coreDoesNotReachIntoTheApplication() {
        noClasses().that().resideInAnyPackage(CORE)
                .should().dependOnClassesThat().resideInAnyPackage(
                        "org.facefit.ui..", "org.facefit.render..", "org.facefit.cli..", "org.facefit.launch..")
                .because("data flows one way: core -> render -> ui")
                .allowEmptyShould(true)
                .check(CLASSES);
    }

    @Test
    void commandLineAndApplicationMeetOnlyInTheLauncher() {
        classes().that().resideInAPackage("org.facefit.cli..")
                .should().onlyHaveDependentClassesThat().resideInAnyPackage("org.facefit.cli..", "org.facefit.launch..")
                .because("the headless commands run without the desktop application; the launcher composes the two")
                .check(CLASSES);
        classes().that().resideInAPackage("org.facefit.ui..")
                .should().onlyHaveDependentClassesThat().resideInAnyPackage("org.facefit.ui..", "org.facefit.launch..")
                .because("the desktop application is started by the launcher only")
                .check(CLASSES);
    }

    @Test
    void noCyclesBetweenPackages() {
        slices().matching("org.facefit.(**)")
                .should().beFreeOfCycles()
                .because("each package builds on the ones below it")
                .check(CLASSES);
    }
}
