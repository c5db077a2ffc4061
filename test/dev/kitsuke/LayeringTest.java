package dev.kitsuke;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.lang.ArchRule;
import org.junit.jupiter.api.Test;

/**
 * Only the user interface, the renderer, the command line and the figure gallery (it paints the pattern
 * editor and composes pictures) may touch AWT, Swing or LWJGL.
 */
class LayeringTest {
    private static final JavaClasses CLASSES = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("dev.kitsuke");

    @Test
    void coreDoesNotUseWindowingOrGl() {
        ArchRule rule = noClasses()
                .that().resideOutsideOfPackages("dev.kitsuke.ui..", "dev.kitsuke.render..", "dev.kitsuke.cli..", "dev.kitsuke.reproduce..")
                .should().dependOnClassesThat().resideInAnyPackage("java.awt..", "javax.swing..", "org.lwjgl..");
        rule.check(CLASSES);
    }

    /** The gallery sits on top, as the command line does: only the command line may call it, so the rest stays headless. */
    @Test
    void onlyTheCommandLineUsesTheGallery() {
        ArchRule rule = noClasses()
                .that().resideOutsideOfPackages("dev.kitsuke.reproduce..", "dev.kitsuke.cli..")
                .should().dependOnClassesThat().resideInAPackage("dev.kitsuke.reproduce..");
        rule.check(CLASSES);
    }

    @Test
    void theRuleSeesTheClassesItGuards() {
        // a rule over an empty import would pass vacuously: make sure the layers are there
        org.assertj.core.api.Assertions.assertThat(CLASSES.containPackage("dev.kitsuke.mesh")).isTrue();
        org.assertj.core.api.Assertions.assertThat(CLASSES.containPackage("dev.kitsuke.render")).isTrue();
    }
}
