#!/usr/bin/env bash
# valvesph set-up and entry point.
#   ./valvesph.sh demo   install what is missing, build, run the built-in demo case
#   ./valvesph.sh test   install what is missing, build, run the tests (nonzero on failure)
#   ./valvesph.sh build  install what is missing and build
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${VALVESPH_BUILD_DIR:-$root/build}"
jobs="${VALVESPH_JOBS:-$(nproc)}"
# OpenMP threads sleep at barriers instead of spinning (much faster on a shared machine).
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"

setup() {
  bash "$root/scripts/install_deps.sh"
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$build.configure.log" 2>&1 || {
      cat "$build.configure.log"; echo "valvesph: cmake configure failed" >&2; exit 1; }
  fi
  cmake --build "$build" -j "$jobs"
}

case "${1:-}" in
  build)
    setup
    ;;
  demo)
    setup
    "$build/bin/valvesph" demo --out "${VALVESPH_DEMO_OUT:-$root/demo_out}"
    ;;
  test)
    setup
    # A test that did not run fails the command unless its skip is declared expected.
    rm -f "$build/ctest_junit.xml"
    status=0
    ctest --test-dir "$build" --output-on-failure -LE bench -j "$jobs" \
      --output-junit ctest_junit.xml || status=$?
    bash "$root/scripts/check_skips.sh" "$build/ctest_junit.xml" "$root/tests/expected_skips.txt" ||
      { [ "$status" -ne 0 ] || status=1; }
    exit "$status"
    ;;
  *)
    echo "usage: ./valvesph.sh demo | test | build" >&2
    exit 2
    ;;
esac
