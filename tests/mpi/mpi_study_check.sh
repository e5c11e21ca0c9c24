#!/usr/bin/env bash
# `mpirun -n 2 cablenet study` against `cablenet study` in one process (docs/studies.md, "Across
# machines"): results.csv identical column by column but for wall_time [s] and worker, both
# ranks ran cases, rank 0 alone printed, a re-run under mpirun reads every case back, and a bad
# study file or a missing MPI library stops every rank with one message.
#   tests/mpi/mpi_study_check.sh CABLENET_BINARY SOURCE_DIR WORK_DIR CABLENET_MPI
# Exit 77 (ctest: skipped) when the build has no MPI, except under CI=true (.ci/run), where it fails.
set -euo pipefail
cablenet="$1" root="$2" work="$3" with_mpi="$4"
if [ "$with_mpi" != ON ] || ! command -v mpirun >/dev/null; then
  echo "skipped: this build has no MPI (CABLENET_MPI=$with_mpi; scripts/install-deps.sh installs OpenMPI)"
  # CI installs OpenMPI (scripts/install-deps.sh): there a skip would hide a broken setup.
  [ "${CI:-}" != true ] || { echo "FAIL: CI=true, and the MPI study must run" >&2; exit 1; }
  exit 77
fi
rm -rf "$work" && mkdir -p "$work"
# CI runs as root; a container may have no network (shared memory between the two ranks only).
mpi=(mpirun --allow-run-as-root --oversubscribe --mca btl self,vader -n 2)
fail() { echo "FAIL: $*" >&2; exit 1; }

# The single tow at six speeds, 100 s each (30 ms of work a case, so that rank 1, however late
# its start, finds cases left): quantities from the steady state and from the run.
cat >"$work/speeds.json" <<JSON
{"base": "$root/examples/single_tow.json",
 "parameters": [{"path": "/nodes/ship/motion/speed", "values": [3, 3.5, 4, 4.5, 5, 5.5]}],
 "run": {"duration": 100},
 "quantities": [{"name": "depth", "pointer": "/nodes/depressor/depth [m]/mean"},
                {"name": "heave", "pointer": "/nodes/depressor/heave_amplitude [m]"},
                {"name": "steady_depth", "pointer": "/steady_state/nodes/depressor/depth [m]"}]}
JSON
"$cablenet" study "$work/speeds.json" --out "$work/one" --jobs 1 --quiet --no-figures
"${mpi[@]}" "$cablenet" study "$work/speeds.json" --out "$work/two" --jobs 1 --no-figures 2>"$work/two.err"
[ "$(grep -c '^study: ' "$work/two.err")" = 6 ] || fail "expected rank 0's 6 progress lines:
$(cat "$work/two.err")"
grep -q '^results: ' "$work/two.err" || fail "no final report"
[ ! -e "$work/two/.cablenet.lock" ] || fail "the folder's lock was left behind"
[ "$(ls "$work/one/cases")" = "$(ls "$work/two/cases")" ] || fail "the case folders differ"

# Column by column but wall_time and worker; `expect_worker` is a regular expression every row's worker matches.
compare() {
  /usr/bin/python3 - "$work/one/results.csv" "$1" "$2" "$3" <<'PY'
import csv, re, sys
one, other, expect_worker, expect_ranks = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
a, b = list(csv.DictReader(open(one))), list(csv.DictReader(open(other)))
assert len(a) == len(b) == 6, (len(a), len(b))
assert list(a[0].keys()) == list(b[0].keys()), "headers differ"
for ra, rb in zip(a, b):
    for column in ra:
        if column in ("wall_time [s]", "worker"):
            continue
        assert ra[column] == rb[column], f"case {ra['case']}, {column}: {ra[column]!r} != {rb[column]!r}"
    assert ra["status"] == "ok", ra
    assert re.fullmatch(expect_worker, rb["worker"]), f"case {rb['case']}: worker {rb['worker']!r}"
ranks = {row["worker"].split(":")[0] for row in b}
assert len(ranks) == expect_ranks, f"ranks that ran cases: {sorted(ranks)}"
print(f"{other}: 6 rows equal to the single process's, workers {[row['worker'] for row in b]}")
PY
}
compare "$work/two/results.csv" '[01]:0' 2

# Resume: the same command again runs nothing.
"${mpi[@]}" "$cablenet" study "$work/speeds.json" --out "$work/two" --jobs 1 --quiet --no-figures
compare "$work/two/results.csv" cached 1

# A misspelt path: exit 2, the message once, nothing run.
sed 's|/nodes/ship/motion/speed|/nodes/shp/motion/speed|' "$work/speeds.json" >"$work/bad.json"
code=0
"${mpi[@]}" "$cablenet" study "$work/bad.json" --out "$work/bad" --quiet --no-figures 2>"$work/bad.err" || code=$?
[ "$code" = 2 ] || fail "bad study: exit $code, expected 2: $(cat "$work/bad.err")"
[ "$(grep -c 'did you mean "ship"' "$work/bad.err")" = 1 ] || fail "bad study: message not printed once:
$(cat "$work/bad.err")"
[ ! -e "$work/bad" ] || fail "bad study: its folder was made"

# Without the MPI library (a build without MPI) the study is refused, never run twice into one folder.
code=0
CABLENET_STUDY_MPI_LIBRARY="$work/missing.so" "${mpi[@]}" "$cablenet" study "$work/speeds.json" \
  --out "$work/none" --quiet --no-figures 2>"$work/none.err" || code=$?
[ "$code" = 1 ] || fail "no library: exit $code, expected 1: $(cat "$work/none.err")"
[ "$(grep -c 'was not found' "$work/none.err")" = 1 ] || fail "no library: message not printed once:
$(cat "$work/none.err")"
[ ! -e "$work/none" ] || fail "no library: the study ran"
echo "mpi study check: ok"
