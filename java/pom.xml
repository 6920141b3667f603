<?xml version="1.0" encoding="UTF-8"?>
<!-- pixsrp's tables as an Orekit RadiationSensitive (docs/orekit.md). Built and tested by
     scripts/setup.sh and the test run (ctest java.orekit) when a JDK and Maven are present. -->
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <groupId>org.pixsrp</groupId>
  <artifactId>pixsrp-orekit</artifactId>
  <version>0.1.0</version>
  <packaging>jar</packaging>
  <name>pixsrp-orekit</name>
  <description>pixsrp SRP tables (grid and EPS, with their partials) as an Orekit RadiationSensitive</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <!-- orekit-jpype 13.1.9.0 runs Orekit 13.1.9; 13.1.8 is the newest 13.1 Maven Central served
         here, and the API this module uses is the same in both. -->
    <orekit.version>13.1.8</orekit.version>
    <junit.version>5.14.5</junit.version>
    <!-- Where it builds: java/target by default; CMake builds it in its own tree. -->
    <pixsrp.java.build>${project.basedir}/target</pixsrp.java.build>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.orekit</groupId>
      <artifactId>orekit</artifactId>
      <version>${orekit.version}</version>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <directory>${pixsrp.java.build}</directory>
    <finalName>pixsrp-orekit</finalName>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.13.0</version>
        <configuration>
          <compilerArgs><arg>-Xlint:all</arg></compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <!-- The reference values written by `pixsrp eval` (tests/java_orekit.sh); without them
               the comparison against the C++ library is skipped, the other tests run. -->
          <systemPropertyVariables>
            <pixsrp.reference>${pixsrp.reference}</pixsrp.reference>
          </systemPropertyVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <!-- Orekit and Hipparchus beside the jar (target/lib), for `java -cp` and the Python adapter
             when orekit-jpype is not the one giving them. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <version>3.8.1</version>
        <executions>
          <execution>
            <id>copy-runtime</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
