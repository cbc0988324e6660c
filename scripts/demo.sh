#!/usr/bin/env bash
# The main job on a real scan from CGAL's data set (no file to supply): intrinsic simplification
# of the 100k-point building scan to 10 % (the function's default), with its density report.
# Usage: bash scripts/demo.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target intrinsic_simplify
"$build/src/intrinsic_simplify" -o "$build/building_10k.ply" --percent 10 --report "$build/building_10k.json"
echo "written: $build/building_10k.ply (kept points in progressive order, property insertion_radius)" >&2
