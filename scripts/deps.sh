#!/usr/bin/env bash
# Installs the Debian packages rfptbench needs, and only those that are missing.
# Needs no network when everything is present; needs root (apt-get) otherwise.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libmujoco-dev libqhull-dev          # MuJoCo 2.2.2; its CMake package needs qhull's headers
  libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev
  libpcg-cpp-dev                      # random streams of the robustness models (method §9)
  libsqlite3-dev                      # the sweep store (method §10)
  libnlopt-cxx-dev                    # the fair tuner's search (method §11)
  libhdf5-dev python3-h5py            # trace = "hdf5" and the tools that read it
  slurmctld slurmd slurm-client munge # the one-node Slurm cluster of tests/slurm (make test)
  libosmesa6-dev                      # off-screen rendering
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev
  clang libfuzzer-14-dev              # make fuzz (and its short run in make test)
  valgrind                            # make bench-instr (Callgrind instruction counts)
  python3-matplotlib                  # figures (tools/figures.py)
  pybind11-dev python3-numpy          # the Python module rfptbench (python/)
  python3-pandas python3-pytest       # its runs() DataFrame; its tests
  chromium                            # headless check of results/index.html
  chromium-driver python3-selenium    # drives chromium in tests/page/test_page.py
)

source "$(dirname "$0")/apt_missing.sh"
install_missing deps -- "${packages[@]}"
