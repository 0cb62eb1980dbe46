<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 http://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>org.facefit</groupId>
  <artifactId>facefit</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <name>FaceFit</name>
  <description>Turns a generic 3D head into a particular person's head by texture-mapping feedback.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <lwjgl.version>3.4.3</lwjgl.version>
    <lwjgl3-awt.version>0.2.3</lwjgl3-awt.version>
    <joml.version>1.10.8</joml.version>
    <!-- EJML 0.43.1 is the version BoofCV 1.1.7 is built against; one EJML on the class path. -->
    <ejml.version>0.43.1</ejml.version>
    <boofcv.version>1.1.7</boofcv.version>
    <jserialcomm.version>2.11.4</jserialcomm.version>
    <jackson.version>2.23.0</jackson.version>
    <!-- 1.23.2: the last release served with natives for Linux, macOS and Windows in one jar (1.24.x lacks macOS) -->
    <onnxruntime.version>1.23.2</onnxruntime.version>
    <flatlaf.version>3.8</flatlaf.version>
    <junit.version>5.14.5</junit.version>
    <jmh.version>1.37</jmh.version>
    <archunit.version>1.5.0</archunit.version>
    <!-- test only: the independent glTF reader that checks GlbWriter's output -->
    <jgltf.version>2.0.4</jgltf.version>
    <!-- Test groups that need OpenGL or a display run in forks of their own (see surefire below). -->
    <!-- tests never touch the user's recovery folder or preferences (autosaves, recent files) -->
    <surefire.fork.args>-Xmx2g -Dfacefit.recoveryDir=${project.build.directory}/test-recovery -Djava.util.prefs.userRoot=${project.build.directory}/test-prefs -Dfacefit.cacheDir=${project.build.directory}/test-cache</surefire.fork.args>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.lwjgl</groupId>
        <artifactId>lwjgl-bom</artifactId>
        <version>${lwjgl.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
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
    <dependency><groupId>org.joml</groupId><artifactId>joml</artifactId><version>${joml.version}</version></dependency>

    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-jawt</artifactId></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId><classifier>natives-linux</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId><classifier>natives-windows</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId><classifier>natives-macos</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl</artifactId><classifier>natives-macos-arm64</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId><classifier>natives-linux</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId><classifier>natives-windows</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId><classifier>natives-macos</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-opengl</artifactId><classifier>natives-macos-arm64</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId><classifier>natives-linux</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId><classifier>natives-windows</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId><classifier>natives-macos</classifier></dependency>
    <dependency><groupId>org.lwjgl</groupId><artifactId>lwjgl-glfw</artifactId><classifier>natives-macos-arm64</classifier></dependency>
    <dependency>
      <groupId>org.lwjglx</groupId>
      <artifactId>lwjgl3-awt</artifactId>
      <version>${lwjgl3-awt.version}</version>
      <exclusions>
        <!-- lwjgl3-awt also pulls Vulkan; FaceFit draws with OpenGL only. -->
        <exclusion><groupId>org.lwjgl</groupId><artifactId>lwjgl-vulkan</artifactId></exclusion>
      </exclusions>
    </dependency>

    <dependency><groupId>org.ejml</groupId><artifactId>ejml-all</artifactId><version>${ejml.version}</version></dependency>
    <dependency><groupId>org.boofcv</groupId><artifactId>boofcv-core</artifactId><version>${boofcv.version}</version></dependency>
    <dependency><groupId>org.boofcv</groupId><artifactId>boofcv-io</artifactId><version>${boofcv.version}</version></dependency>
    <dependency><groupId>com.fazecast</groupId><artifactId>jSerialComm</artifactId><version>${jserialcomm.version}</version></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId><version>${jackson.version}</version></dependency>
    <dependency><groupId>com.microsoft.onnxruntime</groupId><artifactId>onnxruntime</artifactId><version>${onnxruntime.version}</version></dependency>
    <dependency><groupId>com.formdev</groupId><artifactId>flatlaf</artifactId><version>${flatlaf.version}</version></dependency>

    <dependency><groupId>org.junit.jupiter</groupId><artifactId>junit-jupiter</artifactId><scope>test</scope></dependency>
    <dependency><groupId>com.tngtech.archunit</groupId><artifactId>archunit-junit5</artifactId><version>${archunit.version}</version><scope>test</scope></dependency>
    <dependency>
      <groupId>de.javagl</groupId><artifactId>jgltf-model</artifactId><version>${jgltf.version}</version><scope>test</scope>
      <!-- it asks for Jackson 2.13; the application's Jackson serves it (dependencyConvergence) -->
      <exclusions>
        <exclusion><groupId>com.fasterxml.jackson.core</groupId><artifactId>*</artifactId></exclusion>
      </exclusions>
    </dependency>
    <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-core</artifactId><version>${jmh.version}</version><scope>test</scope></dependency>
    <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-generator-annprocess</artifactId><version>${jmh.version}</version><scope>test</scope></dependency>
  </dependencies>

  <build>
    <finalName>facefit</finalName>
    <pluginManagement>
      <!-- Plugins Maven binds or calls without a version in this file (clean, install, deploy, site;
           dependency:build-classpath from ./bench): pinned so that an offline build never falls back
           to the super-POM's defaults, which are not in the local repository. -->
      <plugins>
        <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-clean-plugin</artifactId><version>3.4.1</version></plugin>
        <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-install-plugin</artifactId><version>3.1.4</version></plugin>
        <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-deploy-plugin</artifactId><version>3.1.4</version></plugin>
        <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-site-plugin</artifactId><version>3.21.0</version></plugin>
        <plugin><groupId>org.apache.maven.plugins</groupId><artifactId>maven-dependency-plugin</artifactId><version>3.8.1</version></plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-enforcer-plugin</artifactId>
        <version>3.5.0</version>
        <executions>
          <execution>
            <id>enforce</id>
            <goals><goal>enforce</goal></goals>
            <configuration>
              <rules>
                <requireJavaVersion><version>[17,)</version></requireJavaVersion>
                <requireMavenVersion><version>[3.8,)</version></requireMavenVersion>
                <dependencyConvergence/>
              </rules>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <version>3.14.1</version>
        <configuration>
          <release>17</release>
          <compilerArgs><arg>-Xlint:all,-processing,-serial</arg></compilerArgs>
          <annotationProcessorPaths>
            <path><groupId>org.openjdk.jmh</groupId><artifactId>jmh-generator-annprocess</artifactId><version>${jmh.version}</version></path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-resources-plugin</artifactId>
        <version>3.3.1</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <version>3.5.4</version>
        <configuration>
          <!-- Core tests: no display, no OpenGL. -->
          <excludedGroups>gl,window,serial</excludedGroups>
          <argLine>${surefire.fork.args} -Djava.awt.headless=true</argLine>
          <trimStackTrace>false</trimStackTrace>
          <redirectTestOutputToFile>true</redirectTestOutputToFile>
        </configuration>
        <executions>
          <execution>
            <!-- Offscreen OpenGL (GLFW Null platform + OSMesa) in a JVM of its own. -->
            <id>gl-tests</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <groups>gl</groups>
              <excludedGroups>window,serial</excludedGroups>
              <reportsDirectory>${project.build.directory}/surefire-reports-gl</reportsDirectory>
            </configuration>
          </execution>
          <execution>
            <!-- Swing windows with an AWTGLCanvas under Xvfb, in a JVM of its own. -->
            <id>window-tests</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <groups>window</groups>
              <excludedGroups>gl,serial</excludedGroups>
              <argLine>${surefire.fork.args}</argLine>
              <reportsDirectory>${project.build.directory}/surefire-reports-window</reportsDirectory>
            </configuration>
          </execution>
          <execution>
            <!-- Real serial ports: socat pty pairs. -->
            <id>serial-tests</id>
            <goals><goal>test</goal></goals>
            <configuration>
              <groups>serial</groups>
              <excludedGroups>gl,window</excludedGroups>
              <reportsDirectory>${project.build.directory}/surefire-reports-serial</reportsDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <version>3.4.2</version>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.facefit.launch.Launcher</mainClass>
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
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
</project>
