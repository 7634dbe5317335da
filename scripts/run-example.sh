#!/usr/bin/env bash
# Sets everything up on a fresh Debian 12 machine (as root), then runs the main job on the
# bundled example scene and writes its results to results/two-buildings/.
# Usage: scripts/run-example.sh [scene.xml] [output folder]
set -euo pipefail
cd "$(dirname "$0")/.."
scene="${1:-examples/two-buildings/scene.xml}"
out="${2:-results/two-buildings}"
bash scripts/build.sh release
build/release/apps/urbanray/urbanray run "$scene" --out "$out"
