#!/usr/bin/env bash
# The main job on a real scan from CGAL's data set (no file to supply): geodesic distances on the
# kitten scan. Usage: bash scripts/demo.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
bash "$root/scripts/install_dependencies.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target intrinsic_geodesics
"$build/src/intrinsic_geodesics" -o "$build/kitten_geodesics.ply"
