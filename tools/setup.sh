#!/usr/bin/env bash
# Installs what Reef needs on a fresh Debian 12 machine, only what is missing.
#   tools/setup.sh          what building and running reefc needs (three.js included: the
#                           HTML page inlines it at build time)
#   tools/setup.sh --test   and the test tools: GoogleTest, Google Benchmark, Chromium,
#                           Blender, Neovim, lld, Node and, under tests/tools/, the npm packages (the
#                           Khronos glTF validator, ajv, model-viewer and the SARIF 2.1.0
#                           schema that ships with Microsoft's SARIF multitool)
set -euo pipefail
cd "$(dirname "$0")/.."

with_tests=0
case "${1:-}" in
  "") ;;
  --test) with_tests=1 ;;
  *) echo "usage: tools/setup.sh [--test]" >&2; exit 2 ;;
esac

packages=(cmake make g++ pkg-config ccache
  nlohmann-json3-dev libglm-dev libcgal-dev libtinygltf-dev libyaml-cpp-dev
  libtbb-dev libgmp-dev libmpfr-dev libboost-dev libstb-dev libcli11-dev libjs-three libgif-dev libcpp-httplib-dev)
if [ "$with_tests" -eq 1 ]; then
  packages+=(libgtest-dev libgmock-dev libbenchmark-dev chromium
    blender python3-numpy neovim lld)  # Blender opens the animated .glb in a test; Neovim drives reefc lsp; lld links the tests
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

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
[ "$with_tests" -eq 1 ] || exit 0

tools_missing=0
for m in gltf-validator ajv ajv-formats yaml @microsoft/sarif-multitool-linux @google/model-viewer; do
  [ -d "tests/tools/node_modules/$m" ] || tools_missing=1
done
if [ "$tools_missing" -eq 1 ]; then
  echo "setup: installing the npm test tools"
  (cd tests/tools && npm ci --silent --no-audit --no-fund)
fi
