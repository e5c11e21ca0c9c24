#!/usr/bin/env bash
# Fuzzes the topology loader (tests/fuzz/loader_fuzz.cpp) and `run --resume` on damaged
# checkpoints and results files (tests/fuzz/resume_fuzz.cpp) with libFuzzer for a bounded time
# in all: two thirds of SECONDS for the loader, the rest for the resume.
#
#   scripts/fuzz.sh [SECONDS] [SEED]      defaults: 60 s, seed 1
#
# Builds cablenet_fuzz_loader with clang in build-fuzz/ (-fsanitize=fuzzer,address,undefined),
# seeds the working corpus tests/fuzz/corpus/ (generated, not committed; kept between runs so a
# longer campaign resumes where the last stopped) from the shipped topologies and examples, the
# broken-topology table, the committed fuzz seeds and regressions, and runs libFuzzer with the
# dictionary tests/fuzz/cablenet.dict. Exit code 0 when no crash was found; otherwise non-zero,
# and the path of the crashing input is printed (docs/reliability.md, "Fuzzing").
# Environment: FUZZ_JOBS=N runs N parallel fuzzing processes (default 1), FUZZ_ARGS adds
# libFuzzer options.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds="${1:-60}"
seed="${2:-1}"
case "$seconds$seed" in
  *[!0-9]*) echo "usage: scripts/fuzz.sh [SECONDS] [SEED] (whole numbers)" >&2; exit 1 ;;
esac
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (Debian: apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }

build=build-fuzz
corpus=tests/fuzz/corpus
artifacts="$build/fuzz-artifacts"
dict=tests/fuzz/cablenet.dict

CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCABLENET_FUZZ=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target cablenet_fuzz_loader cablenet_fuzz_resume

mkdir -p "$corpus" "$artifacts"
shopt -s nullglob globstar
for f in topologies/*.json examples/**/*.json tests/reliability/broken/*.json \
         tests/fuzz/seeds/*.json tests/reliability/fuzz_regressions/*.json; do
  # Named by content, so re-seeding never duplicates an input.
  cp "$f" "$corpus/seed-$(sha1sum "$f" | cut -c1-16).json"
done
rm -f "$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*

loader_seconds=$(( seconds * 2 / 3 ))
resume_seconds=$(( seconds - loader_seconds ))
resume_corpus=tests/fuzz/corpus-resume
mkdir -p "$resume_corpus"
cp tests/fuzz/resume_seeds/*.bin "$resume_corpus"/

echo "fuzz.sh: loader ${loader_seconds} s, seed ${seed}, corpus $corpus ($(ls "$corpus" | wc -l) inputs)"
status=0
# -timeout: a single input running longer is a hang (reported as a crash);
# -rss_limit_mb: so is an input that needs more memory; -max_len as in loader_fuzz.cpp.
# quarantine_size_mb: a smaller use-after-free window than ASan's 256 MB keeps a long run's
# RSS (about 1 GB after 10 minutes and 6 600 corpus inputs) well inside -rss_limit_mb.
ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:quarantine_size_mb=64}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
"$build/cablenet_fuzz_loader" "$corpus" \
  -dict="$dict" -max_total_time="$loader_seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
  -max_len=4096 -artifact_prefix="$artifacts/" -print_final_stats=1 \
  ${FUZZ_JOBS:+-jobs=$FUZZ_JOBS -workers=$FUZZ_JOBS} ${FUZZ_ARGS:-} \
  2>"$build/fuzz.log" || status=$?
tail -n 30 "$build/fuzz.log"

# The resume target: each input is an edit script for one file of a fixed run's folder
# (tests/fuzz/resume_entry.hpp); one input resumes a 1.5 s run, so a few per second under ASan.
echo "fuzz.sh: resume ${resume_seconds} s, seed ${seed}, corpus $resume_corpus ($(ls "$resume_corpus" | wc -l) inputs)"
if [ "$status" -eq 0 ]; then
  ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:quarantine_size_mb=64}" \
  UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}" \
  "$build/cablenet_fuzz_resume" "$resume_corpus" \
    -max_total_time="$resume_seconds" -seed="$seed" -timeout=10 -rss_limit_mb=2048 \
    -max_len=256 -artifact_prefix="$artifacts/" -print_final_stats=1 ${FUZZ_ARGS:-} \
    2>"$build/fuzz-resume.log" || status=$?
  tail -n 15 "$build/fuzz-resume.log"
fi

found=("$artifacts"/crash-* "$artifacts"/leak-* "$artifacts"/timeout-* "$artifacts"/oom-*)
if [ "$status" -ne 0 ] || [ "${#found[@]}" -gt 0 ]; then
  echo "fuzz.sh: FAILED (libFuzzer exit $status); full log: $build/fuzz.log" >&2
  for f in "${found[@]}"; do echo "fuzz.sh: crashing input: $f" >&2; done
  echo "fuzz.sh: reproduce with: $build/cablenet_fuzz_loader FILE (or cablenet_fuzz_resume FILE); then add" \
       "FILE to tests/reliability/fuzz_regressions/ (or tests/fuzz/resume_seeds/) (docs/reliability.md)" >&2
  exit 1
fi
echo "fuzz.sh: no crash in ${seconds} s ($(ls "$corpus" | wc -l) loader and $(ls "$resume_corpus" | wc -l) resume corpus inputs)"
