#!/usr/bin/env bash
# Remakes the figures of the user manual (doc/Intrinsic_simplification/fig/*.png) from real runs
# of the command-line tool and the benchmark: installs what it needs (apt-get, with sudo when not
# root), builds build/src/intrinsic_simplify and build/benchmark/benchmark_simplification in
# Release when they are missing, and runs scripts/make_figures.py, which prints the numbers each
# figure shows.
# Usage: bash scripts/make_figures.sh [BUILD_DIR] [FIGURE...]   (default: every figure)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
[ $# -gt 0 ] && shift
bash "$root/scripts/install_dependencies.sh"
packages=(python3 python3-matplotlib python3-numpy python3-scipy)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "installing: ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
if [ ! -x "$build/src/intrinsic_simplify" ] || [ ! -x "$build/benchmark/benchmark_simplification" ] \
   || [ ! -d "$build/cgal_data/data/points_3" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$build" -j"$(nproc)" --target intrinsic_simplify benchmark_simplification
fi
# Debian's interpreter, which sees the packages apt-get installs (a python3 earlier on PATH, such
# as a pyenv shim, may not).
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" "$root/scripts/make_figures.py" --build "$build" "$@"
