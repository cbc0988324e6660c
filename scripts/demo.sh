#!/usr/bin/env bash
# The main job on a real scan from CGAL's data set (no file to supply): intrinsic simplification
# of the 100k-point building scan to 1000 points, with its density report.
# Usage: bash scripts/demo.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target intrinsic_simplify
"$build/src/intrinsic_simplify" -o "$build/building_1000.ply" --size 1000 --report "$build/building_1000.json"
echo "written: $build/building_1000.ply (kept points in progressive order, property insertion_radius)" >&2
