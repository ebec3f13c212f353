#!/bin/sh
# run.sh - the BoofCV peer benchmark (see README.md).
#
#   run.sh FILE...                     time linear FILE..., then time algebraic FILE...
#   run.sh time linear|algebraic [OPTIONS] FILE...
#   run.sh estimate linear|algebraic FILE...
#   run.sh accuracy FILE...
#   run.sh version | --build
#
# Builds the program with Maven (BoofCV 1.1.7 from Maven Central) when `mvn`
# and a JDK are there, and only when a source or the pom is newer than the
# build; otherwise prints a "skipped" line and exits 0, like the Ceres
# benchmark, which is built only when Ceres is found. JAVA_HOME picks the JDK
# (default: the java/javac on PATH); JAVA_OPTS the JVM flags (default: fixed
# 512 MiB heap and the serial collector, so no parallel GC threads compete
# with the benchmark thread on a small machine). MVN_OPTS_EXTRA is passed to mvn
# (e.g. -o to build offline from the local repository).
set -eu
HERE=$(cd "$(dirname "$0")" && pwd)
TARGET=$HERE/target
JAR=$TARGET/bench-boofcv-1.0.jar
CPFILE=$TARGET/classpath.txt

skip() {
    echo "bench_boofcv: skipped: $*"
    exit 0
}

if [ -n "${JAVA_HOME:-}" ]; then
    JAVA=$JAVA_HOME/bin/java
    JAVAC=$JAVA_HOME/bin/javac
else
    JAVA=$(command -v java || true)
    JAVAC=$(command -v javac || true)
fi
[ -n "$JAVA" ] && [ -x "$JAVA" ] || skip "no java (set JAVA_HOME or put a JDK on PATH)"

needs_build() {
    [ -f "$JAR" ] && [ -f "$CPFILE" ] || return 0
    [ -n "$(find "$HERE/pom.xml" "$HERE/src" -newer "$JAR" -type f 2>/dev/null | head -n 1)" ]
}

if needs_build; then
    command -v mvn >/dev/null 2>&1 || skip "Maven (mvn) not found"
    [ -n "$JAVAC" ] && [ -x "$JAVAC" ] || skip "no JDK compiler (javac) found"
    log=$(mktemp)
    # shellcheck disable=SC2086
    if ! mvn -q -B ${MVN_OPTS_EXTRA:-} -f "$HERE/pom.xml" package >"$log" 2>&1; then
        echo "bench_boofcv: Maven build failed:" >&2
        tail -n 40 "$log" >&2
        rm -f "$log"
        exit 1
    fi
    rm -f "$log"
    touch "$JAR"
fi

[ "${1:-}" = --build ] && { echo "bench_boofcv: built $JAR"; exit 0; }
[ $# -gt 0 ] || { echo "usage: run.sh FILE... | run.sh time|estimate|accuracy|version ARGS..." >&2; exit 2; }

# shellcheck disable=SC2086
java_run() {
    "$JAVA" ${JAVA_OPTS:--Xms512m -Xmx512m -XX:+UseSerialGC} \
        -cp "$JAR:$(cat "$CPFILE")" libtrifocal.bench.boofcv.Main "$@"
}

case $1 in
time | estimate | accuracy | version | help | --help | -h)
    java_run "$@"
    ;;
*)
    java_run time linear "$@"
    java_run time algebraic "$@"
    ;;
esac
