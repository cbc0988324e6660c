#!/usr/bin/env bash
# Installs what the package needs on Debian 12 (bookworm): compiler, CMake, CGAL (and its data set,
# shipped by libcgal-demo), Eigen, Boost (Heap, Test), TBB, CLI11 and nlohmann-json (the tool), Python 3
# (the tool's bad-input tests), doxygen (the manual: the CMake target doc).
set -euo pipefail
packages=(g++ make cmake libcgal-dev libcgal-demo libeigen3-dev libboost-dev libboost-test-dev libtbb-dev libcli11-dev nlohmann-json3-dev python3 doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "installing: ${missing[*]}" >&2
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
