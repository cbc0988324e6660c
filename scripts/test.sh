#!/usr/bin/env bash
# Builds everything (Release) and runs the whole test suite; then builds again in BUILD_DIR-sanitize
# with AddressSanitizer + UndefinedBehaviorSanitizer (-O1, see INTRINSIC_SIMPLIFICATION_SANITIZE in
# CMakeLists.txt) and runs the suite again under them: any finding (memory error, leak, undefined
# behaviour) fails its test with the sanitizer's report and stack.
# The Release pass also builds the manual (the CMake target `doc`: doxygen, failing on any warning).
# Usage: bash scripts/test.sh [BUILD_DIR]   (default build/, and build-sanitize/)
# INTRINSIC_SIMPLIFICATION_SANITIZE=<list> picks the sanitizers (default address,undefined); set
# empty, the sanitizer pass is skipped.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
sanitizers="${INTRINSIC_SIMPLIFICATION_SANITIZE-address,undefined}"
jobs="$(nproc)"
bash "$root/scripts/install_dependencies.sh"

echo "== Release build and tests in $build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs"
(cd "$build" && ctest --output-on-failure -j"$jobs")
echo "== Manual (doxygen, warnings are errors) in $build/doc/html"
cmake --build "$build" --target doc
echo "== Release pass: ${SECONDS} s"

[ -n "$sanitizers" ] || exit 0
start=$SECONDS
sbuild="$build-sanitize"
echo "== Sanitizer ($sanitizers) build and tests in $sbuild"
cmake -S "$root" -B "$sbuild" -DCMAKE_BUILD_TYPE=Release \
      -DINTRINSIC_SIMPLIFICATION_SANITIZE="$sanitizers" >/dev/null
cmake --build "$sbuild" -j"$jobs"
# The examples are not built here (examples/CMakeLists.txt): the tests run their code paths sanitized.
# A finding exits with code 86, which no test expects (the tool's own errors are 1 and 2, and its
# tests check the code): a report can never pass for an expected failure. LSan checks leaks at exit;
# TBB (its worker threads, tbbmalloc) reports none, so no suppression file is needed.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:exitcode=86"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=86"
# Boost.Test would catch a SEGV itself and print only its own one-line message; leave it to ASan,
# which prints the stack.
export BOOST_TEST_CATCH_SYSTEM_ERRORS=no
# install_and_use_package runs only in the Release pass: it builds the consumer as a separate user
# project, with that project's own Release flags (the sanitizer option is not part of the installed
# package), so here it would compile and run the same unsanitized program again. Its code path
# (intrinsic_simplify_point_set on a plane patch) runs sanitized in test_simplify.
cd "$sbuild"
if ! ctest --output-on-failure -j"$jobs" -E '^install_and_use_package$'; then
  echo "== Sanitizer ($sanitizers) pass FAILED in $sbuild: see the report above" \
       "(the test's output holds the sanitizer's stack; rerun one with ctest -R NAME -V)" >&2
  exit 1
fi
echo "== Sanitizer pass: $((SECONDS - start)) s"
