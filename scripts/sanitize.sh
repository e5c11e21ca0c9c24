#!/usr/bin/env bash
# Builds cablenet_tests with AddressSanitizer + UndefinedBehaviorSanitizer (CABLENET_SANITIZE=ON:
# -O1, assertions on) in build-asan/ and runs the labelled subset under them, halting on the
# first error (docs/reliability.md, "Sanitizers").
#
#   scripts/sanitize.sh [TAG ...]     default: unit conformance reliability validation cli
#
# Every group, less the tests tagged [slow]: those repeat code paths the rest cover (dense
# finite differences over every shipped topology, a refined convergence study, an hour-long run,
# a mooring's depth passes) at ten to fifty times the cost under ASan; the Release suite runs
# them. The groups run side by side, one per core, each into its own log, printed when it ends.
# The [reliability] and [cli] tests start the sanitized cablenet binary as a child process, so
# loading, solving, signals and writing are checked too (docs/reliability.md, "Sanitizers").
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

logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
run_group() {  # tag: runs [tag] less [slow] into its log; the status says clean or not
  local t0
  t0=$(date +%s)
  if "$build/cablenet_tests" "[$1]~[slow]" >"$logs/$1.log" 2>&1; then
    echo "sanitize.sh: [$1] clean under ASan/UBSan ($(( $(date +%s) - t0 )) s)" >>"$logs/$1.log"
  else
    echo "sanitize.sh: [$1] FAILED under ASan/UBSan (see the report above)" >>"$logs/$1.log"
    return 1
  fi
}

status=0
slots=$(nproc)
pending=()
for tag in "${tags[@]}"; do
  run_group "$tag" &
  pending+=("$!:$tag")
  if [ ${#pending[@]} -ge "$slots" ]; then
    job=${pending[0]}
    pending=("${pending[@]:1}")
    wait "${job%%:*}" || status=1
    cat "$logs/${job#*:}.log"
  fi
done
for job in "${pending[@]}"; do
  wait "${job%%:*}" || status=1
  cat "$logs/${job#*:}.log"
done
echo "sanitize.sh: build $(( built - start )) s, tests $(( $(date +%s) - built )) s"
exit "$status"
