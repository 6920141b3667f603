#!/usr/bin/env bash
# run_java.sh SOURCE_DIR BUILD_DIR: the Orekit adapter's JUnit tests (java/, docs/orekit.md), built in
# BUILD_DIR/java by scripts/setup.sh, offline. Exit 77 (skipped) without a JDK or Maven.
set -u
src=$1
build=$2
for tool in javac mvn; do
  if ! command -v "$tool" >/dev/null; then
    echo "no $tool on this machine: the Orekit adapter (java/) is not built or tested: skipped"
    exit 77
  fi
done
exec mvn -q -B -o -f "$src/java/pom.xml" "-Dpixsrp.java.build=$build/java" test
