# Sourced by the shell tests run by ctest (`. tests/lib/prelude.sh NAME "$@"`): every one takes
# RUBBLE WORKDIR, starts in a fresh WORKDIR and fails (never skips) with a FAIL: line.
# Sets: rubble, work, tests (this tests/ folder); defines fail and need.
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
