#!/usr/bin/env bash
# Installs the Debian packages tribosph needs, if any is missing.
# As root it runs apt-get; otherwise it prints the exact command and fails.
set -euo pipefail
packages=(g++ make cmake libtomlplusplus-dev libcli11-dev libfmt-dev nlohmann-json3-dev
          libgtest-dev libbenchmark-dev libhdf5-dev libhdf5-openmpi-dev libopenmpi-dev openmpi-bin python3-matplotlib
          python3-numpy python3-h5py python3-pytest pybind11-dev libfftw3-dev pkgconf time)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
cmd="apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "tribosph: missing Debian packages: ${missing[*]}" >&2
  echo "run as root:  $cmd" >&2
  exit 1
fi
echo "tribosph: installing ${missing[*]}" >&2
bash -c "$cmd"
