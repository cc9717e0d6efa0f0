#!/usr/bin/env bash
# Installs every Debian package wrinkle needs to build, test and run headless (Debian 12, as root).
# Idempotent: when everything is present it returns in well under a second without touching apt.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libvulkan-dev vulkan-validationlayers mesa-vulkan-drivers
  glslang-dev glslang-tools spirv-tools
  libglfw3-dev libimgui-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libopenimageio-dev openimageio-tools libpng-dev libturbojpeg0-dev libdeflate-dev libfftw3-dev
  libtomlplusplus-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth fonts-dejavu-core
  clang # scripts/fuzz.sh: libFuzzer (-fsanitize=fuzzer), the fuzz preset only
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "setup: done"
