#!/usr/bin/env bash
# Installs the Debian 12 packages geode needs, only those missing (apt-get as root).
set -euo pipefail
PKGS=(cmake make g++ pkg-config libgtest-dev
      libocct-foundation-dev libocct-modeling-data-dev libocct-modeling-algorithms-dev
      libocct-data-exchange-dev libocct-ocaf-dev
      libtet1.5-dev libeigen3-dev libexodusii-dev libtbb-dev libcli11-dev nlohmann-json3-dev
      libglpk-dev libtomlplusplus-dev
      gmsh python3-gmsh python3-numpy python3-meshio python3-netcdf4  # the peer and the checker
      libjs-three chromium freecad-python3)  # report 3D view (inlined), its headless test, FreeCAD macro test
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "geode: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
