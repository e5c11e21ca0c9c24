#!/usr/bin/env bash
# Instructions per time step of the single tow at several segment counts, counted by
# valgrind's callgrind (repeatable on a noisy machine, unlike time), and the fitted log-log
# slope of instructions per step against unknowns (issue 4: at most 1.2 from 300 to 30 000).
#
# Only the stepping loop is counted: `cablenet bench` brackets it with callgrind client
# requests (CALLGRIND_START/STOP_INSTRUMENTATION) and valgrind runs with
# --instr-atstart=no, so loading and the steady start are neither counted nor slowed down
# much. Each size runs STEPS steps (the same for all, so that every size sees the same
# stretch of the wave case) in one process (--no-fork).
#
# With --spread, the seismic spread instead (issue 17): spreads of 1, 2, 4, 8, 12 streamers
# written by scripts/make_seismic_spread.py (--no-turn, 300 s; outputs on, as the file sets),
# STEPS steps each (default 40 here) under callgrind, and the wall time per step of the same
# loop without valgrind (`cablenet bench --only spread`, the file's 200 steps, fastest of 3);
# both slopes are fitted against the number of streamers, and printed against unknowns too,
# with the fill nnz(L+U)/nnz(A) after the counted steps and after the timed run.
#
# usage: scripts/callgrind_slope.sh [BUILD_DIR] [--segments 300,3000,30000] [--steps 10]
#                                   [--json FILE] [--jacobian reuse|exact]
#                                   [--spread [--streamers 1,2,4,8,12]]
#   BUILD_DIR  a Release build with the cablenet binary (default: build)
#   --json     also write the counts machine-readably (scripts/plot_bench.py --callgrind)
# Prints one line per size and the slope. Takes about two minutes on a 2-core machine
# (--spread: about seven, eleven at a load of 3).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build"
segments="300,3000,30000"
steps=10
json=""
spread=0
streamers="1,2,4,8,12"
steps_given=0
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --segments) segments="$2"; shift 2 ;;
    --steps) steps="$2"; steps_given=1; shift 2 ;;
    --spread) spread=1; shift ;;
    --streamers) streamers="$2"; shift 2 ;;
    --json) json="$2"; shift 2 ;;
    --jacobian) extra+=(--jacobian "$2"); shift 2 ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    -*) echo "callgrind_slope.sh: unknown option $1" >&2; exit 1 ;;
    *) build="$(cd "$1" && pwd)"; shift ;;
  esac
done
bin="$build/cablenet"
[[ -x "$bin" ]] || { echo "callgrind_slope.sh: no $bin (build Release first: scripts/build.sh)" >&2; exit 1; }
command -v valgrind >/dev/null || { echo "callgrind_slope.sh: valgrind is not installed" >&2; exit 1; }
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || { echo "callgrind_slope.sh: --steps expects a positive whole number" >&2; exit 1; }

work="$(mktemp -d /tmp/cablenet-callgrind-XXXXXX)"
trap 'rm -rf "$work"' EXIT
results="$work/results.tsv"
: >"$results"

if [[ "$spread" == 1 ]]; then
  [[ "$steps_given" == 1 ]] || steps=40
  IFS=',' read -r -a counts <<<"$streamers"
  for n in "${counts[@]}"; do
    [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "callgrind_slope.sh: bad streamer count '$n'" >&2; exit 1; }
    file="$work/spread_$n.json"
    /usr/bin/python3 "$root/scripts/make_seismic_spread.py" --streamers "$n" --no-turn --duration 300 "$file" >/dev/null
    dt="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["simulation"]["dt"])' "$file")"
    duration="$(/usr/bin/python3 -c "print($steps * $dt)")"
    # Wall time first, without valgrind: the replica's loop over the file's 300 s, fastest of 3.
    "$bin" bench --only spread --spread-file "$file" --spread-as-run off --repeat 3 "${extra[@]}" \
      --json "$work/wall.$n.json" >"$work/wall.$n.txt" 2>&1 || {
      echo "callgrind_slope.sh: the timed run with $n streamers failed:" >&2
      tail -20 "$work/wall.$n.txt" >&2
      exit 1
    }
    valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$work/cg.$n" \
      "$bin" bench --only spread --spread-file "$file" --spread-duration "$duration" --spread-as-run off \
      --no-fork "${extra[@]}" --json "$work/bench.$n.json" >"$work/bench.$n.txt" 2>"$work/valgrind.$n.txt" || {
      echo "callgrind_slope.sh: the run with $n streamers failed:" >&2
      tail -20 "$work/valgrind.$n.txt" >&2
      exit 1
    }
    ir="$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$work/cg.$n" | head -1)"
    [[ "${ir:-0}" -gt 0 ]] || { echo "callgrind_slope.sh: no instructions counted for $n streamers" >&2; exit 1; }
    /usr/bin/python3 - "$work/bench.$n.json" "$work/wall.$n.json" "$ir" "$n" >>"$results" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))["spread"]["cases"][0]
w = json.load(open(sys.argv[2]))["spread"]["cases"][0]
print("\t".join(str(v) for v in (
    sys.argv[4], c["unknowns"], c["nonzeros"], c["steps"], round(c["newton_iterations"]), c["jacobians"],
    sys.argv[3], w["steps"], w["iterations_per_step"], w["loop_us_per_step"], w["us_per_step"],
    w["steady"]["wall_seconds"], c["factor_nonzeros"], w["factor_nonzeros"])))
EOF
  done
  /usr/bin/python3 - "$results" "$json" "$("$bin" --version)" "$steps" <<'EOF'
import json, math, sys
def slope(x, y):
    lx, ly = [math.log(v) for v in x], [math.log(v) for v in y]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
rows = [line.split("\t") for line in open(sys.argv[1]) if line.strip()]
cases = []
print(f"# seismic spread, no turn: callgrind instructions of {sys.argv[4]} steps after the steady start, "
      f"and wall time per step over 300 s, fastest of 3 ({sys.argv[3]})")
print(f"{'streamers':>9} {'unknowns':>9} {'nonzeros':>9} {'iters':>6} {'jac':>5} {'instr/step':>12} "
      f"{'instr/st/unk':>12} {'wall it/st':>10} {'wall us/st':>10} {'solve us/st':>11} {'steady s':>8} "
      f"{'fill 40':>7} {'fill end':>8}")
for n, unk, nnz, steps, its, jac, ir, wsteps, wits, wloop, wsolve, steady, lu, wlu in rows:
    c = {"streamers": int(n), "unknowns": int(unk), "nonzeros": int(nnz), "steps": int(steps),
         "newton_iterations": int(its), "jacobians": int(jac), "instructions": int(ir),
         "instructions_per_step": int(ir) / int(steps), "wall_steps": int(wsteps),
         "wall_iterations_per_step": float(wits), "wall_us_per_step": float(wloop),
         "wall_solve_us_per_step": float(wsolve), "steady_wall_seconds": float(steady),
         "factor_nonzeros": int(lu), "wall_factor_nonzeros": int(wlu)}
    cases.append(c)
    print(f"{c['streamers']:9d} {c['unknowns']:9d} {c['nonzeros']:9d} {c['newton_iterations']:6d} {c['jacobians']:5d} "
          f"{c['instructions_per_step']:12.4g} {c['instructions_per_step'] / c['unknowns']:12.0f} "
          f"{c['wall_iterations_per_step']:10.2f} {c['wall_us_per_step']:10.0f} {c['wall_solve_us_per_step']:11.0f} "
          f"{c['steady_wall_seconds']:8.2f} {c['factor_nonzeros'] / c['nonzeros']:7.2f} "
          f"{c['wall_factor_nonzeros'] / c['nonzeros']:8.2f}")
fit = {}
if len(cases) >= 2:
    for against in ("streamers", "unknowns"):
        x = [c[against] for c in cases]
        fit[against] = {"instructions": slope(x, [c["instructions_per_step"] for c in cases]),
                        "wall": slope(x, [c["wall_us_per_step"] for c in cases])}
        print(f"# fitted log-log slope of cost per step against {against}: {fit[against]['instructions']:.3f} "
              f"(instructions), {fit[against]['wall']:.3f} (wall); 1 = linear")
if sys.argv[2]:
    with open(sys.argv[2], "w") as f:
        json.dump({"tool": "valgrind --tool=callgrind --instr-atstart=no", "case": "seismic spread",
                   "version": sys.argv[3], "cases": cases, "slope": fit}, f, indent=2)
    print(f"# written to {sys.argv[2]}")
EOF
  exit 0
fi

IFS=',' read -r -a sizes <<<"$segments"
for n in "${sizes[@]}"; do
  [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "callgrind_slope.sh: bad segment count '$n'" >&2; exit 1; }
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$work/cg.$n" \
    "$bin" bench --only single --segments "$n" --steps "$steps" --no-fork "${extra[@]}" \
    --json "$work/bench.$n.json" >"$work/bench.$n.txt" 2>"$work/valgrind.$n.txt" || {
    echo "callgrind_slope.sh: the run with $n segments failed:" >&2
    tail -20 "$work/valgrind.$n.txt" >&2
    exit 1
  }
  # "totals:" is the collected count ("summary:" reads 0 with --instr-atstart=no).
  ir="$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$work/cg.$n" | head -1)"
  [[ "${ir:-0}" -gt 0 ]] || { echo "callgrind_slope.sh: no instructions counted for $n segments" >&2; exit 1; }
  /usr/bin/python3 - "$work/bench.$n.json" "$ir" "$n" >>"$results" <<'EOF'
import json, sys
c = json.load(open(sys.argv[1]))["single"]["cases"][0]
ir = int(sys.argv[2])
print(f"{sys.argv[3]}\t{c['unknowns']}\t{c['steps']}\t{c['newton_iterations']:.0f}\t{c['jacobians']}\t{ir}")
EOF
done

/usr/bin/python3 - "$results" "$json" "$("$bin" --version)" "$steps" <<'EOF'
import json, math, sys
rows = [line.split("\t") for line in open(sys.argv[1]) if line.strip()]
cases = []
print(f"# callgrind instruction counts of the stepping loop, single tow, {sys.argv[4]} steps per size ({sys.argv[3]})")
print(f"{'segments':>9} {'unknowns':>9} {'steps':>6} {'iters':>6} {'jac':>5} {'instructions':>14} {'per step':>13} {'per step/unk':>13}")
for seg, unk, steps, its, jac, ir in rows:
    seg, unk, steps, its, jac, ir = int(seg), int(unk), int(steps), int(its), int(jac), int(ir)
    per = ir / steps
    cases.append({"segments": seg, "unknowns": unk, "steps": steps, "newton_iterations": its,
                  "jacobians": jac, "instructions": ir, "instructions_per_step": per})
    print(f"{seg:9d} {unk:9d} {steps:6d} {its:6d} {jac:5d} {ir:14d} {per:13.4g} {per / unk:13.1f}")
slope = float("nan")
if len(cases) >= 2:
    lx = [math.log(c["unknowns"]) for c in cases]
    ly = [math.log(c["instructions_per_step"]) for c in cases]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    slope = sum((a - mx) * (b - my) for a, b in zip(lx, ly)) / sum((a - mx) ** 2 for a in lx)
    print(f"# fitted slope of log(instructions per step) against log(unknowns): {slope:.3f} (1 = linear)")
if sys.argv[2]:
    with open(sys.argv[2], "w") as f:
        json.dump({"tool": "valgrind --tool=callgrind --instr-atstart=no", "version": sys.argv[3],
                   "cases": cases, "slope": slope}, f, indent=2)
    print(f"# written to {sys.argv[2]}")
EOF
