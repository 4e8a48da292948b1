#!/usr/bin/env bash
# Installs the paper's tool and its free sibling for `make bench-peers` (bench/peers/):
# Debian's scilab-cli (Scilab without its GUI) and octave, and only those that are missing.
# Not part of `make deps` or `make test`: rfptbench neither builds nor tests against them
# (the peers' agreement test is skipped when they are absent).
# Needs no network when both are present; needs root (apt-get) otherwise.
set -euo pipefail

packages=(
  scilab-cli   # bench/peers/closed_loop.sce (scilab-cli -nb -f ...)
  octave       # bench/peers/closed_loop.m   (octave --no-gui -q ...)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "deps-peers: all ${#packages[@]} Debian packages present"
  exit 0
fi

echo "deps-peers: missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  echo "deps-peers: not root; install them with: sudo apt-get install ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "deps-peers: installed ${missing[*]}"
