#!/usr/bin/env bash
# Installs everything urbanray needs to build and test, from Debian 12 packages only.
# Run as root on a fresh machine; does nothing when every package is already there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  # scripts/check-module-dependencies.py (a CTest test) and the other Python scripts
  python3
  # scripts/check-format.sh (a CTest test): the sources as .clang-format writes them
  clang-format
  libembree-dev libtbb-dev libpugixml-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libbenchmark-dev
  libpng-dev
  # city models: GEOS for polygon booleans (party walls, merged faces, repairs); GDAL for
  # zipped models and rasters; PROJ for their latitude and longitude
  libgeos-dev libgdal-dev libproj-dev
  # CityGML and OBJ models
  libcitygml-dev libtinyobjloader-dev
  # urbanray view: GLFW windows with OpenGL (Mesa's software renderer where there is no GPU),
  # and a virtual X display for running it headless (xvfb-run, as the tests do)
  libglfw3-dev libgl-dev libgl1-mesa-dri xvfb xauth
)

missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
    missing+=("$package")
done

if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
