#!/usr/bin/env bash
# Installs what is missing, builds, and runs a topology (default: the paper's two-part tow).
# Extra arguments go to 'cablenet run', e.g. scripts/run.sh examples/single_tow.json --duration 60
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
file="${1:-topologies/two_part_tow.json}"
shift || true
build/cablenet run "$file" "$@"
