#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build geode, mesh the bundled sample assembly
# and print its quality summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
sample=build/models/assembly3.step
echo "== geode info $sample" >&2
build/cli/geode info "$sample"
# The model after imprint and merge, its conformal boundary quads, then the all-hex mesh (each volume
# routed: the block mapped, the boss swept, the base by Geode; one block per volume, conformal
# across the shared faces) with its quality summary.
echo "== geode surface $sample -o build/assembly3_surface.vtu" >&2
build/cli/geode surface "$sample" -o build/assembly3_surface.vtu
echo "== geode mesh $sample -o build/assembly3.exo --hexes 20000" >&2
build/cli/geode mesh "$sample" -o build/assembly3.exo --hexes 20000
