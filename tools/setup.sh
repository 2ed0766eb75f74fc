#!/usr/bin/env bash
# Installs what Reef needs on a fresh Debian 12 machine: the Debian packages it builds
# with (only those missing; three.js for the viewer page, Chromium to test that page) and
# the npm test tools (the Khronos glTF validator, ajv, and the SARIF 2.1.0 schema that
# ships with Microsoft's SARIF multitool).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake make g++ pkg-config ccache
  nlohmann-json3-dev libglm-dev libcgal-dev libtinygltf-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev libgmp-dev libmpfr-dev libboost-dev
  libstb-dev libcli11-dev libjs-three chromium libgif-dev
  blender python3-numpy)  # Blender opens the animated .glb in a test
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

tools_missing=0
for m in gltf-validator ajv ajv-formats yaml @microsoft/sarif-multitool-linux @google/model-viewer; do
  [ -d "tests/tools/node_modules/$m" ] || tools_missing=1
done
if [ "$tools_missing" -eq 1 ]; then
  echo "setup: installing the npm test tools"
  (cd tests/tools && npm ci --silent --no-audit --no-fund)
fi
