#!/usr/bin/env bash
# Builds the web page: orient compiled to WebAssembly with Debian 12's emscripten
# (installed when missing), and the page beside it, into build/web/:
#   index.html  orient-web.js  orient-page.js  orient.css  orient.js  orient.wasm
# Open build/web/index.html from any static server (python3 -m http.server -d build/web).
set -euo pipefail
cd "$(dirname "$0")/.."
command -v em++ > /dev/null 2>&1 || bash scripts/apt-install.sh emscripten
bash scripts/apt-install.sh node-acorn  # (emscripten's JS optimizer needs it)
# Debian's JS libraries, for a node that does not look there itself (NodeSource's).
export NODE_PATH=/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}
bash scripts/apt-install.sh libglm-dev libcli11-dev nlohmann-json3-dev cmake ninja-build
# The header-only libraries, and nothing else of the host's /usr/include.
deps=build/web-cmake/include
mkdir -p "$deps"
for d in glm CLI nlohmann; do ln -sfn "/usr/include/$d" "$deps/$d"; done
emcmake cmake -S . -B build/web-cmake -G Ninja -DCMAKE_BUILD_TYPE=Release -DORIENT_BUILD_TESTS=OFF \
  -DORIENT_WEB_INCLUDE="$PWD/$deps" > build/web-cmake.log 2>&1 || { cat build/web-cmake.log; exit 1; }
cmake --build build/web-cmake --target orient -j2
mkdir -p build/web
cp build/web-cmake/orient.js build/web-cmake/orient.wasm build/web/
cp web/index.html web/orient-web.js web/orient-page.js web/orient.css build/web/
echo "web: build/web/index.html ($(du -k build/web/orient.wasm | cut -f1) KiB of wasm)"
