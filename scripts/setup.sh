#!/usr/bin/env bash
# Installs every Debian 12 package rubble needs. Idempotent: packages already present are skipped,
# so a second run does nothing and needs no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libgtest-dev libgmock-dev libbenchmark-dev   # tests and benchmarks
  libeigen3-dev libtomlplusplus-dev            # sim: fits, scene files
  nlohmann-json3-dev libcli11-dev              # sim/io: JSON files; app: command lines
  libbox2d-dev                                 # sim/backends/box2d
  libosmesa6-dev libpng-dev libfreetype-dev libjpeg-dev fonts-dejavu-core   # render
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev   # movies (H.264 via libx264)
  libplplot-dev plplot-driver-cairo            # plots (PNG, SVG, PDF)
  libcpp-httplib-dev libreadline-dev           # rubble view (HTTP server); the shell's prompt
  tmux chromium                                # the shell's terminal test; the browser test
  slurm-wlm munge                              # tests -L slurm: a one-node cluster (scripts/slurm)
  python3-ase python3-paraview paraview xvfb   # exports read by ASE and ParaView (tests)
  lammps openmpi-bin                           # export-lammps decks run by LAMMPS (tests, bench)
  clang libclang-rt-14-dev                     # tests -L fuzz: libFuzzer targets (scripts/fuzz.sh)
)
# Node.js runs the browser test's driver (playwright-core). A machine that already has a node and
# npm (another distribution's packages) keeps them: Debian's npm would conflict with those.
command -v npm > /dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The browser test's npm packages, exactly as tests/browser/package-lock.json pins them; again
# only when the lock file changed since the last install.
browser="$(dirname "$0")/../tests/browser"
stamp="$browser/node_modules/.rubble-lock.sha256"
lock_sum=$(sha256sum "$browser/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$lock_sum" ]; then
  echo "setup: npm ci in tests/browser"
  (cd "$browser" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$lock_sum" > "$stamp"
else
  echo "setup: tests/browser/node_modules matches package-lock.json"
fi
