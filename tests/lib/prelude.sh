# Sourced by the shell tests run by ctest (`. tests/lib/prelude.sh NAME "$@"`): every one takes
# RUBBLE WORKDIR, starts in a fresh WORKDIR and fails (never skips) with a FAIL: line.
# Sets: rubble, work, tests (this tests/ folder); defines fail, need and tiny_scene.
rubble=${2:?usage: $1 RUBBLE WORKDIR}
work=${3:?usage: $1 RUBBLE WORKDIR}
tests=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$work"
mkdir -p "$work"
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
# need TOOL...: each on PATH (or an existing path), else a FAIL naming the setup script.
need() {
  local tool
  for tool; do
    command -v "$tool" > /dev/null || fail "'$tool' missing: run scripts/setup.sh"
  done
}
# tiny_scene FILE: a 25-grain scene with a 1 s period, for tests that need a run, not physics.
tiny_scene() {
  cat > "$1" <<'TOML'
name = "tiny"
[grains]
n_large = 5
n_small = 20
[quake]
period = 1.0
duration = 0.1
TOML
}
