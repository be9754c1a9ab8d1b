#!/usr/bin/env bash
# Installs the Debian 12 packages fleet builds and tests with (uses sudo when not root).
set -euo pipefail
packages=(cmake g++ make pkg-config libompl-dev libfcl-dev libccd-dev libeigen3-dev libboost-dev
          libboost-serialization-dev libboost-filesystem-dev libboost-program-options-dev libyaml-cpp-dev
          nlohmann-json3-dev libcairo2-dev libcli11-dev libbenchmark-dev libgtest-dev ompl-demos sqlite3 clang-format
          python3 binutils)
sudo=""
[[ $(id -u) -eq 0 ]] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${packages[@]}"
