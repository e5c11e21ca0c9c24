#!/usr/bin/env bash
# Builds cablenet_tests with AddressSanitizer + UndefinedBehaviorSanitizer (CABLENET_SANITIZE=ON:
# -O1, assertions on) in build-asan/ and runs the labelled subset under them, halting on the
# first error (docs/reliability.md, "Sanitizers").
#
#   scripts/sanitize.sh [TAG ...]     default: unit conformance reliability validation cli
#
# Every group, as they are cheap: measured on the 2-core machine, unit 1.3 s, conformance 2.7 s,
# validation 6 s, cli 2 s, reliability about 30 s under ASan/UBSan; the build is what costs
# (docs/reliability.md, "Sanitizers"). The [reliability] and [cli] tests start the sanitized
# cablenet binary as a child process, so loading, solving, signals and writing are checked too.
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-asan
tags=("$@")
[ ${#tags[@]} -gt 0 ] || tags=(unit conformance reliability validation cli)

start=$(date +%s)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCABLENET_SANITIZE=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target cablenet_tests
built=$(date +%s)

# halt_on_error + abort_on_error: the first report fails the run (and UBSan is already built
# with -fno-sanitize-recover). detect_leaks: LeakSanitizer at exit. The same settings reach
# the cablenet children the [reliability] tests start.
export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:report_error_type=1"

status=0
for tag in "${tags[@]}"; do
  t0=$(date +%s)
  if "$build/cablenet_tests" "[$tag]"; then
    echo "sanitize.sh: [$tag] clean under ASan/UBSan ($(( $(date +%s) - t0 )) s)"
  else
    echo "sanitize.sh: [$tag] FAILED under ASan/UBSan (see the report above)" >&2
    status=1
  fi
done
echo "sanitize.sh: build $(( built - start )) s, tests $(( $(date +%s) - built )) s"
exit "$status"
