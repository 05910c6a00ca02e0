package io.github.stpiwc;

import static com.tngtech.archunit.core.domain.JavaCall.Predicates.target;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.assignableTo;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideOutsideOfPackage;
import static com.tngtech.archunit.core.domain.properties.HasOwner.Predicates.With.owner;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static com.tngtech.archunit.library.dependencies.SlicesRuleDefinition.slices;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import io.github.stpiwc.matching.Matcher;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The packages depend on each other one way, only the strategy factory knows every strategy, only
 * the fleet job knows Flink and Kafka, and each shared job (XML parsing, plane geometry) has one home.
 */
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

    @Test
    void onlyTheFleetPackageKnowsFlinkOrKafka() {
        noClasses().that().resideOutsideOfPackage("io.github.stpiwc.fleet..")
                .should().dependOnClassesThat().resideInAnyPackage("org.apache.flink..", "org.apache.kafka..")
                .check(MAIN);
    }

    @Test
    void onlyTheServerPackageKnowsJettyOrPrometheus() {
        noClasses().that().resideOutsideOfPackage("io.github.stpiwc.server..")
                .should().dependOnClassesThat().resideInAnyPackage("org.eclipse.jetty..", "io.prometheus..")
                .check(MAIN);
    }

    @Test
    void tpKnowsNothingOfTheThesisVariants() {
        noClasses().that().resideInAPackage("io.github.stpiwc.tp..")
                .should().dependOnClassesThat().resideInAPackage("io.github.stpiwc.iwc..")
                .check(MAIN);
    }

    @ParameterizedTest
    @ValueSource(strings = {"geo", "xml"})
    void planeGeometryAndTheXmlParserDependOnNoOtherPackageOfOurs(String leaf) {
        String own = "io.github.stpiwc." + leaf + "..";
        noClasses().that().resideInAPackage(own)
                .should().dependOnClassesThat(resideInAPackage("io.github.stpiwc..").and(resideOutsideOfPackage(own)))
                .check(MAIN);
    }

    @Test
    void onlyTheXmlPackageMakesAnXmlParser() {
        noClasses().that().resideOutsideOfPackage("io.github.stpiwc.xml..")
                .should().dependOnClassesThat().haveFullyQualifiedName("javax.xml.parsers.SAXParserFactory")
                .orShould().dependOnClassesThat().haveFullyQualifiedName("javax.xml.parsers.DocumentBuilderFactory")
                .check(MAIN);
    }
}
