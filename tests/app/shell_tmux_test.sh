#!/usr/bin/env bash
# `rubble shell` typed into as a person would, in tmux (send-keys, capture-pane): Tab completion
# of commands and scene keys, history with the Up arrow, Ctrl-C at the prompt (drops the line)
# and during `run` (back to the prompt with the pile as it was).
#   shell_tmux_test.sh RUBBLE WORKDIR
set -euo pipefail
rubble=$1
work=$2
rm -rf "$work" && mkdir -p "$work"
cat > "$work/tiny.toml" <<'TOML'
name = "tiny"
[grains]
n_large = 20
n_small = 80
[quake]
period = 2.0
duration = 0.2
TOML

sock="rubble-tmux-test-$$"  # a server of its own: never the user's tmux
tm() { tmux -L "$sock" "$@"; }
cleanup() { tm kill-server 2>/dev/null || true; }
trap cleanup EXIT

# capture-pane drops trailing blanks: a prompt "rubble> " reads "rubble>".
screen() { tm capture-pane -p -t t -S -200; }
fail() {
  echo "FAIL: $1"
  echo "---- screen ----"
  screen
  exit 1
}
# wait_for PATTERN [SECONDS]: until the screen shows PATTERN (an extended regex).
wait_for() {
  local pattern=$1 limit=${2:-20} i
  for ((i = 0; i < limit * 10; i++)); do
    screen | grep -Eq -- "$pattern" && return 0
    sleep 0.1
  done
  fail "the screen never showed /$pattern/"
}
count() { screen | grep -Ec -- "$1" || true; }

tm new-session -d -s t -x 150 -y 60 \
  "cd '$work' && RUBBLE_HISTORY='$work/history' '$rubble' shell tiny.toml; echo SHELL-EXITED \$?; sleep 30"
wait_for '^rubble> ?$'

# Completion of a command: "sta" + Tab is "status".
tm send-keys -t t 'sta' Tab
wait_for '^rubble> status ?$'
tm send-keys -t t Enter
wait_for 'period 0, step 0'

# Completion of a scene key: "set contact.m" + Tab is "set contact.mu=" (no space after the =).
tm send-keys -t t 'set contact.m' Tab
wait_for '^rubble> set contact\.mu=$'
tm send-keys -t t '0.55' Enter
tm send-keys -t t 'keys' Enter
wait_for '^mu += 0\.55'

# History: Up recalls the last line ("hash"), so two equal hashes appear.
tm send-keys -t t 'hash' Enter
wait_for '^[0-9a-f]{16}$'
tm send-keys -t t Up
wait_for '^rubble> hash$'
tm send-keys -t t Enter
for ((i = 0; i < 50 && $(count '^[0-9a-f]{16}$') < 2; i++)); do sleep 0.1; done
[ "$(screen | grep -E '^[0-9a-f]{16}$' | sort -u | wc -l)" -eq 1 ] || fail "Up did not recall hash"
[ "$(count '^[0-9a-f]{16}$')" -eq 2 ] || fail "expected two hash lines"

# Ctrl-C at the prompt: the line is dropped, the shell stays.
tm send-keys -t t 'garbage typed'
wait_for '^rubble> garbage typed$'
tm send-keys -t t C-c
tm send-keys -t t 'check' Enter
wait_for 'dt'
[ "$(count "unknown command 'garbage")" -eq 0 ] || fail "Ctrl-C at the prompt ran the line"

# Ctrl-C during run: back to the prompt, the world intact and usable.
tm send-keys -t t 'run 1000000' Enter
wait_for '^quake 2 '
tm send-keys -t t C-c
wait_for 'interrupted at t = .*the pile is as it was then'
wait_for '^rubble> ?$'
tm send-keys -t t 'run 1' Enter
for ((i = 0; i < 100 && $(count '^quake [0-9]+ +t = ') < 1; i++)); do sleep 0.1; done
tm send-keys -t t 'status' Enter
wait_for '^rubble> status$'
[ "$(count 'SHELL-EXITED')" -eq 0 ] || fail "the shell exited"

tm send-keys -t t 'quit' Enter
wait_for 'SHELL-EXITED 0'
grep -q '^hash$' "$work/history" || fail "the history file does not hold the session's lines"
echo "shell tmux test: completion, history, Ctrl-C at the prompt and during run: ok"
