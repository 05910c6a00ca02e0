<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>io.github.stpiwc</groupId>
  <artifactId>stp-iwc</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>jar</packaging>
  <name>stp-iwc</name>
  <description>Real-time map matching: STP candidate window and IWC candidate scoring</description>

  <licenses>
    <license>
      <name>Apache-2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
      <distribution>repo</distribution>
      <comments>The code; the data in data/ keeps its own licences (data/README.md)</comments>
    </license>
  </licenses>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <jgrapht.version>1.5.2</jgrapht.version>
    <picocli.version>4.7.7</picocli.version>
    <jts.version>1.20.0</jts.version>
    <commons-csv.version>1.14.1</commons-csv.version>
    <jackson.version>2.23.0</jackson.version>
    <fastdoubleparser.version>2.0.1</fastdoubleparser.version>
    <progressbar.version>0.10.2</progressbar.version>
    <!-- the PBF format's own protobuf messages (OSM's osmpbf); PbfReader says why this one -->
    <osmpbf.version>1.6.0</osmpbf.version>
    <junit.version>5.14.2</junit.version>
    <!-- JUnit tags the default test run leaves out; the browser, kafka, cluster, valhalla and osrm profiles run only their tests -->
    <test.excludedGroups>browser,kafka,cluster,valhalla,osrm</test.excludedGroups>
    <test.groups></test.groups>
    <jazzer.version>0.30.0</jazzer.version>
    <archunit.version>1.5.1</archunit.version>
    <!-- Jazzer's sanitizer hooks cost seconds to install: off for the seed-only runs of mvn test,
         on for fuzzing with -Djazzer.hooks=true (README.md, Fuzzing) -->
    <jazzer.hooks>false</jazzer.hooks>
    <!-- the fleet job (io.github.stpiwc.fleet): Flink and the Kafka connector built for it -->
    <flink.version>2.2.1</flink.version>
    <flink-kafka.version>5.0.0-2.2</flink-kafka.version>
    <kafka.version>4.2.0</kafka.version>
    <slf4j.version>2.0.17</slf4j.version>
    <jetty.version>12.1.15</jetty.version>
    <prometheus.version>1.10.0</prometheus.version>
  </properties>

  <dependencyManagement>
    <dependencies>
      <!-- one JUnit Platform version for JUnit and jazzer-junit (which asks for an older one) -->
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.jgrapht</groupId>
      <artifactId>jgrapht-core</artifactId>
      <version>${jgrapht.version}</version>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>${picocli.version}</version>
    </dependency>
    <dependency>
      <groupId>org.locationtech.jts</groupId>
      <artifactId>jts-core</artifactId>
      <version>${jts.version}</version>
    </dependency>
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-csv</artifactId>
      <version>${commons-csv.version}</version>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <groupId>ch.randelshofer</groupId>
      <artifactId>fastdoubleparser</artifactId>
      <version>${fastdoubleparser.version}</version>
    </dependency>
    <dependency>
      <groupId>org.openstreetmap.pbf</groupId>
      <artifactId>osmpbf</artifactId>
      <version>${osmpbf.version}</version>
    </dependency>
    <dependency>
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>${progressbar.version}</version>
    </dependency>
    <!-- the fleet job: in target/stp-iwc-fleet.jar only, never in the CLI jar (shade executions below).
         Optional: this project compiles, tests and shades with them, but a program that depends on
         io.github.stpiwc:stp-iwc does not get them (nor their 60-odd jars); .ci/consumer checks it.
         Not provided: the fleet jar runs embedded (java -jar), so it must carry Flink itself. -->
    <!-- the HTTP server of the serve command (README, "Serve"): in the CLI jar, optional for a library user -->
    <dependency>
      <groupId>org.eclipse.jetty</groupId>
      <artifactId>jetty-server</artifactId>
      <version>${jetty.version}</version>
      <optional>true</optional>
    </dependency>
    <!-- the server's /metrics: Prometheus's own metric types and text format, optional as Jetty -->
    <dependency>
      <groupId>io.prometheus</groupId>
      <artifactId>prometheus-metrics-core</artifactId>
      <version>${prometheus.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>io.prometheus</groupId>
      <artifactId>prometheus-metrics-exposition-textformats</artifactId>
      <version>${prometheus.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-streaming-java</artifactId>
      <version>${flink.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-clients</artifactId>
      <version>${flink.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-connector-files</artifactId>
      <version>${flink.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-connector-datagen</artifactId>
      <version>${flink.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-connector-kafka</artifactId>
      <version>${flink-kafka.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <!-- the state backend option, rocksdb: keyed state on local disk, incremental checkpoints (with RocksDB's native library) -->
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-statebackend-rocksdb</artifactId>
      <version>${flink.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <!-- Flink logs through SLF4J: the fleet jar says nothing but its own progress and errors
           (optional as Flink: the library logs nothing, and a user's program picks its own binding) -->
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
      <version>${slf4j.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-nop</artifactId>
      <version>${slf4j.version}</version>
      <scope>runtime</scope>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.apache.flink</groupId>
      <artifactId>flink-test-utils</artifactId>
      <version>${flink.version}</version>
      <scope>test</scope>
      <exclusions>
        <exclusion>
          <groupId>org.apache.logging.log4j</groupId>
          <artifactId>log4j-slf4j-impl</artifactId>
        </exclusion>
        <exclusion>
          <!-- no JUnit 4 tests here -->
          <groupId>org.junit.vintage</groupId>
          <artifactId>junit-vintage-engine</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <dependency>
      <!-- Kafka's server jars (kafka_2.13, kafka-server, kafka-raft ...): a real broker in the test JVM, KRaft, 127.0.0.1 -->
      <groupId>org.apache.kafka</groupId>
      <artifactId>kafka-test-common-runtime</artifactId>
      <version>${kafka.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- the package dependencies are checked in a test: one way, no cycle -->
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit</artifactId>
      <version>${archunit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>com.code-intelligence</groupId>
      <artifactId>jazzer-junit</artifactId>
      <version>${jazzer.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.2</version>
        <configuration>
          <groups>${test.groups}</groups>
          <excludedGroups>${test.excludedGroups}</excludedGroups>
          <systemPropertyVariables>
            <jazzer.hooks>${jazzer.hooks}</jazzer.hooks>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-install-plugin</artifactId>
        <version>3.1.3</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-clean-plugin</artifactId>
        <version>3.4.0</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <!-- the CLI: the library and its own dependencies only, no Flink, no Kafka -->
          <execution>
            <id>cli</id>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/stp-iwc.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <artifactSet>
                <includes>
                  <include>io.github.stpiwc:stp-iwc</include>
                  <include>org.jgrapht:*</include>
                  <include>org.jheaps:*</include>
                  <include>org.apfloat:*</include>
                  <include>info.picocli:*</include>
                  <include>org.locationtech.jts:*</include>
                  <include>org.apache.commons:commons-csv</include>
                  <include>commons-io:commons-io</include>
                  <include>commons-codec:commons-codec</include>
                  <include>com.fasterxml.jackson.core:*</include>
                  <include>ch.randelshofer:*</include>
                  <include>me.tongfei:*</include>
                  <include>org.jline:*</include>
                  <include>org.openstreetmap.pbf:*</include>
                  <include>com.google.protobuf:*</include>
                  <include>org.eclipse.jetty:*</include>
                  <include>io.prometheus:*</include>
                  <include>org.slf4j:slf4j-api</include>
                  <include>org.slf4j:slf4j-nop</include>
                </includes>
              </artifactSet>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.github.stpiwc.cli.Main</mainClass>
                  <!-- libraries such as the double parser ship faster classes for Java 17 -->
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
              </transformers>
              <filters>
                <filter>
                  <artifact>io.github.stpiwc:stp-iwc</artifact>
                  <excludes>
                    <exclude>io/github/stpiwc/fleet/**</exclude>
                  </excludes>
                </filter>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
          <!-- the fleet job: the library, Flink and the Kafka connector; runs embedded (java -jar) or by flink run -->
          <execution>
            <id>fleet</id>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <outputFile>${project.build.directory}/stp-iwc-fleet.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <!-- the server's HTTP stack is the CLI's, not the fleet job's -->
              <artifactSet>
                <excludes>
                  <exclude>org.eclipse.jetty:*</exclude>
                  <exclude>io.prometheus:*</exclude>
                </excludes>
              </artifactSet>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.github.stpiwc.fleet.FleetMain</mainClass>
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/MANIFEST.MF</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!-- mvn -Pbrowser test: load the HTML report in headless Chromium (needs the chromium command) -->
    <profile>
      <id>browser</id>
      <properties>
        <test.groups>browser</test.groups>
        <test.excludedGroups></test.excludedGroups>
      </properties>
    </profile>
    <!-- mvn -Pvalhalla test: /trace_attributes side by side with pyvalhalla 3.9.1 (.ci/run installs it) -->
    <profile>
      <id>valhalla</id>
      <properties>
        <test.groups>valhalla</test.groups>
        <test.excludedGroups></test.excludedGroups>
      </properties>
    </profile>
    <!-- mvn -Pkafka test: the fleet job against a real Kafka broker started in the test JVM (KRaft, 127.0.0.1) -->
    <profile>
      <id>kafka</id>
      <properties>
        <test.groups>kafka</test.groups>
        <test.excludedGroups></test.excludedGroups>
      </properties>
    </profile>
    <!-- mvn -Posrm test: our /match/v1 side by side with the real osrm-routed (after bash .ci/osrm-setup, with
         -Dosrm.routed=PATH -Dosrm.python=PATH as it prints) -->
    <profile>
      <id>osrm</id>
      <properties>
        <test.groups>osrm</test.groups>
        <test.excludedGroups></test.excludedGroups>
      </properties>
    </profile>
    <!-- mvn -Pcluster verify: the fleet jar (so after package) on a standalone cluster of separate JVMs,
         one JobManager and two TaskManagers, one of them killed mid-stream (FleetClusterTest) -->
    <profile>
      <id>cluster</id>
      <properties>
        <test.groups>cluster</test.groups>
        <test.excludedGroups>browser,kafka,valhalla,osrm</test.excludedGroups>
      </properties>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <executions>
              <execution>
                <id>default-test</id>
                <configuration>
                  <skip>true</skip>
                </configuration>
              </execution>
              <execution>
                <id>cluster</id>
                <phase>integration-test</phase>
                <goals><goal>test</goal></goals>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
