package io.github.stpiwc;

import static com.tngtech.archunit.core.domain.JavaCall.Predicates.target;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.assignableTo;
import static com.tngtech.archunit.core.domain.properties.HasOwner.Predicates.With.owner;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import io.github.stpiwc.matching.Matcher;
import org.junit.jupiter.api.Test;

/** The packages depend on each other one way, and only the strategy factory knows every strategy. */
class PackageDependenciesTest {

    private static final JavaClasses MAIN = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .importPackages("io.github.stpiwc");

    @Test
    void packagesHaveNoCycle() {
        slices().matching("io.github.stpiwc.(*)..").should().beFreeOfCycles().check(MAIN);
    }

    @Test
    void theMatchingContractKnowsNoStrategyPackage() {
        noClasses().that().resideInAPackage("io.github.stpiwc.matching")
                .should().dependOnClassesThat().resideInAnyPackage("io.github.stpiwc.iwc", "io.github.stpiwc.tp",
                        "io.github.stpiwc.api", "io.github.stpiwc.cli")
                .check(MAIN);
    }

    @Test
    void onlyTheFactoryBuildsTheMatchersOfTheStrategies() {
        noClasses().that().resideOutsideOfPackages("io.github.stpiwc.api", "io.github.stpiwc.iwc",
                        "io.github.stpiwc.tp", "io.github.stpiwc.matching")
                .should().callConstructorWhere(target(owner(assignableTo(Matcher.class))))
                .check(MAIN);
    }

    @Test
    void theLibraryKnowsNothingOfTheCommandLine() {
        noClasses().that().resideOutsideOfPackage("io.github.stpiwc.cli")
                .should().dependOnClassesThat().resideInAPackage("io.github.stpiwc.cli")
                .check(MAIN);
    }
}
