#!/usr/bin/env bash
# Installs the Debian 12 packages valvesph needs; idempotent and fast when all are present.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git
  libinsighttoolkit5-dev libvtk9-dev libcgal-dev libeigen3-dev
  libhdf5-dev hdf5-tools libgtest-dev libgmock-dev nlohmann-json3-dev libcli11-dev libssl-dev
  zlib1g-dev
  xvfb xauth snakemake chromium poppler-utils python3
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "valvesph: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "valvesph: packages installed"
