#!/usr/bin/env bash
# Installs every build, test and analysis dependency of formsim from Debian 12 packages.
# Run as root (or with sudo available). Idempotent: when everything is installed it only checks.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config clang-format clang-14 libfuzzer-14-dev
  libbox2d-dev libeigen3-dev libhdf5-dev hdf5-tools libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib python3-pytest python3-yaml
  pybind11-dev python3-pybind11 python3-pandas
  chromium chromium-driver python3-selenium nodejs
  slurm-wlm munge strace
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
