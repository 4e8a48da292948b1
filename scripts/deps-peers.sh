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

source "$(dirname "$0")/apt_missing.sh"
install_missing deps-peers --no-install-recommends -- "${packages[@]}"
