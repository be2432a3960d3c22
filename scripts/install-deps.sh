#!/usr/bin/env bash
# Installs every package LightShop needs to build and test on Debian 12 (apt). Skips the apt run
# when everything is already installed, so the other scripts can call it every time. Arguments
# name extra packages a script needs on top (scripts/fuzz.sh: clang and its fuzzer runtime).
set -euo pipefail
packages=(
  cmake ninja-build pkg-config g++ ccache
  glslang-dev glslang-tools spirv-tools
  libosmesa6-dev libegl-dev libegl-mesa0 libgl1-mesa-dri libgles-dev mesa-utils
  libglfw3-dev libglm-dev libopenimageio-dev openimageio-tools libpng-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libgtest-dev libsquish-dev
  libimgui-dev libstb-dev xdotool
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  xvfb xauth python3 python3-numpy neovim
  python3-dev python3-venv python3-pip pybind11-dev
  emscripten chromium
  slurm-wlm munge
  spirv-tools clang-format-14
  "$@"
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
# One apt run at a time: concurrent builds on one machine wait for each other here.
exec 9>/tmp/lightshop-apt.lock
flock 9
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
