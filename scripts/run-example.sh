#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root), then runs the main job on the
# bundled Gothenburg street canyon and writes its results to results/gothenburg-canyon/.
# Usage: scripts/run-example.sh [scene.xml] [output folder]
set -euo pipefail
cd "$(dirname "$0")/.."
scene="${1:-examples/gothenburg-canyon/scene.xml}"
out="${2:-results/gothenburg-canyon}"
bash scripts/build.sh release
build/release/apps/urbanray/urbanray run "$scene" --out "$out"
