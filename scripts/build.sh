#!/usr/bin/env bash
# Installs the dependencies, configures and builds one CMake preset (default: release).
# Usage: scripts/build.sh [release|debug|sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
bash scripts/install-dependencies.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
