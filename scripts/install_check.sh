#!/usr/bin/env bash
# Installs cablenet to a temporary prefix and uses it as an outside project would
# (docs/extending.md, "Installing cablenet as a package"): tests/install/ and the plug-in
# tests/plugins/good.cpp are copied to a folder outside the tree, configured with only
# CMAKE_PREFIX_PATH pointing at the prefix, built, the plug-in run by the installed program, and
# the conformance kit run on it (by the program, and by a test built against cablenet::conformance);
# the installed Python module, when built, imported from the prefix and run on the same file; and
# the towfish example (examples/custom_body) built, checked and run the same way.
#
#   scripts/install_check.sh [BUILD_DIR]      default: build (configured and built already)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
[ -x "$build/cablenet" ] || { echo "install_check.sh: build $build first (scripts/build.sh)" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
mkdir -p "$work/src"
cp tests/install/CMakeLists.txt tests/install/good_conformance.cpp tests/plugins/good.cpp "$work/src/"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/build" >/dev/null

cat > "$work/tow.json" <<'JSON'
{"name": "install_check", "plugins": ["build/good.so"],
 "cable_types": {"steel": {"mass_per_length": 2.7, "diameter": 0.02, "tangential_drag": 0.02,
                           "normal_drag": 2.0, "axial_stiffness": 2.0e7}},
 "nodes": [{"id": "ship", "type": "ship", "motion": {"type": "constant_velocity", "velocity": [-2.0, 0.0, 0.0]}},
           {"id": "depressor", "type": "plugin_depressor", "diameter": 0.85, "weight_in_water": 19620.0}],
 "cables": [{"id": "tow", "cable_type": "steel", "from": "ship", "to": "depressor", "length": 100.0, "segments": 10}],
 "simulation": {"duration": 3.0, "dt": 0.3}}
JSON
cablenet="$prefix/bin/cablenet"
"$cablenet" validate "$work/tow.json"
"$cablenet" run "$work/tow.json" --out "$work/results" --quiet
grep -q '"test_good"' "$work/results/summary.json"
# The conformance kit, from the installed program and from the author's own test program.
"$cablenet" conformance "$work/tow.json" --type plugin_depressor
"$work/build/good_conformance" "$work/build/good.so" "$work/tow.json" >/dev/null
# The example of docs/extending.md, examples/custom_body (the towfish), as its README has a user
# do it: copied outside the tree, configured with only the prefix, built, its conformance test
# run by its own ctest, and towfish_tow.json run by the installed program through its "plugins"
# key (build/towfish.so beside the file) and validated with --plugin naming the same library.
cp -r examples/custom_body "$work/custom_body"
rm -rf "$work/custom_body/build"
cmake -S "$work/custom_body" -B "$work/custom_body/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/custom_body/build" >/dev/null
(cd "$work/custom_body/build" && ctest --output-on-failure >/dev/null) ||
  { echo "install_check.sh: the towfish example's conformance test failed" >&2; exit 1; }
"$cablenet" run "$work/custom_body/towfish_tow.json" --out "$work/towfish_results" --quiet
grep -q '"towfish"' "$work/towfish_results/summary.json"
"$cablenet" validate "$work/custom_body/towfish_tow.json" --plugin "$work/custom_body/build/towfish.so" >/dev/null
# cablenet plot runs the figure script installed beside the program (share/cablenet/scripts),
# not the source tree's: a stand-in there that leaves a mark must be the one that runs.
scripts="$prefix/share/cablenet/scripts"
[ -f "$scripts/plot_results.py" ] && [ -f "$scripts/plot_study.py" ]
mv "$scripts/plot_results.py" "$work/plot_results.py"
printf 'import pathlib, sys\npathlib.Path(sys.argv[1], "installed-script-ran").touch()\n' > "$scripts/plot_results.py"
"$cablenet" plot "$work/results"
[ -f "$work/results/installed-script-ran" ] || { echo "install_check.sh: cablenet plot did not run the installed script" >&2; exit 1; }
mv "$work/plot_results.py" "$scripts/plot_results.py"
# The installed Python module, when the build has it (docs/python.md), on the same topology.
site="$(echo "$prefix"/lib/python3*/dist-packages)"
if [ -d "$site/cablenet" ]; then
  PYTHONPATH="$site" /usr/bin/python3 -c "
import cablenet, sys
t = cablenet.load(sys.argv[1])
with t.simulation(steady_only=True) as s:
    s.solve_steady()
" "$work/tow.json"
  if ldd "$site"/cablenet/_cablenet*.so | grep -q "$(cd "$build" && pwd)"; then
    echo "install_check.sh: the installed Python module links the build tree's library" >&2; exit 1
  fi
fi
# The installed program finds its library by its own RPATH, not the build tree's.
if ldd "$cablenet" | grep -q "$(cd "$build" && pwd)"; then
  echo "install_check.sh: the installed cablenet links the build tree's library" >&2; exit 1
fi
echo "install_check.sh: installed to a prefix, built the test plug-in and the towfish example with their conformance tests outside the tree, ran them: OK"
