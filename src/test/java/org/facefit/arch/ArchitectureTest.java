package org.facefit.arch;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/**
 * The core of FaceFit (geometry, numerics, mapping, the document) never touches AWT, Swing or
 * LWJGL, so that it runs and is tested without a display or a GPU.
 */
class ArchitectureTest {
    static final String[] CORE = {
        "org.facefit.mesh..", "org.facefit.curve..", "org.facefit.template..", "org.facefit.param..",
        "org.facefit.deform..", "org.facefit.linalg..", "org.facefit.correspond..", "org.facefit.project..",
        "org.facefit.scanner..", "org.facefit.fit..", "org.facefit.data..", "org.facefit.quality..",
        "org.facefit.imaging..", "org.facefit.files..", "org.facefit.mapping..", "org.facefit.texture.."
    };

    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("org.facefit");

    @Test
    void coreIsFreeOfDisplayAndGl() {
        noClasses().that().resideInAnyPackage(CORE)
                .should().dependOnClassesThat().resideInAnyPackage("java.awt..", "javax.swing..", "org.lwjgl..", "org.lwjglx..")
                .because("the core must run without a display (DEVELOPERS.md, Standards: Code)")
                .allowEmptyShould(true)
                .check(CLASSES);
    }

    @Test
    void coreDoesNotReachIntoTheApplication() {
        noClasses().that().resideInAnyPackage(CORE)
                .should().dependOnClassesThat().resideInAnyPackage("org.facefit.ui..", "org.facefit.render..", "org.facefit.cli..")
                .because("data flows one way: core -> render -> ui")
                .allowEmptyShould(true)
                .check(CLASSES);
    }
}
