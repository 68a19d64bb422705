#!/usr/bin/env bash
# `rubble view` as a person starts it: the URL with a token, the ssh -L line, a warning when it
# listens beyond loopback (and none on loopback), 403 without the token, the page with it, and
# Ctrl-C (SIGINT) stops it with status 130.
#   view_command_test.sh RUBBLE WORKDIR
set -euo pipefail
. "$(dirname "$0")/../lib/prelude.sh" view_command_test.sh "$@"
tiny_scene tiny.toml
"$rubble" run tiny.toml --quakes 1 --out run > /dev/null
fail() { echo "FAIL: $1"; [ -f out.txt ] && cat out.txt; exit 1; }

pid=
cleanup() { [ -n "$pid" ] && kill "$pid" 2> /dev/null || true; }
trap cleanup EXIT

# start BIND: a server on a free port; waits for its URL.
start() {
  # The last server's out.txt must go first: the child truncates it only once it runs, and a
  # grep before that would read the last server's URL.
  rm -f out.txt
  "$rubble" view run --port 0 --bind "$1" --out saved > out.txt 2>&1 &
  pid=$!
  for ((i = 0; i < 200; i++)); do
    grep -q 'open http://' out.txt 2> /dev/null && return 0
    sleep 0.05
  done
  fail "no URL printed for --bind $1"
}
# status PATH: the HTTP status of GET PATH on the server (bash's /dev/tcp; no curl needed).
status() {
  local port=$1 path=$2
  exec 3<> "/dev/tcp/127.0.0.1/$port"
  printf 'GET %s HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n' "$path" >&3
  head -1 <&3 | cut -d' ' -f2
  exec 3<&-
}
stop() {
  kill -INT "$pid"
  local rc=0
  wait "$pid" || rc=$?
  pid=
  [ "$rc" -eq 130 ] || fail "Ctrl-C: exit status $rc, expected 130"
}

start 127.0.0.1
url=$(grep -o 'http://[^ ]*' out.txt)
port=$(echo "$url" | sed -E 's|http://[^:]+:([0-9]+)/.*|\1|')
token=${url#*token=}
[[ "$token" =~ ^[0-9a-f]{32}$ ]] || fail "the token is not 128 bits of hex: '$token'"
grep -q "ssh -N -L $port:localhost:$port " out.txt || fail "no ssh -L line for port $port"
grep -q warning out.txt && fail "a warning on loopback"
[ "$(status "$port" /)" = 403 ] || fail "/ without the token is not 403"
[ "$(status "$port" /api/info)" = 403 ] || fail "/api/info without the token is not 403"
[ "$(status "$port" "/?token=$token")" = 200 ] || fail "/ with the token is not 200"
[ "$(status "$port" "/api/frame?w=1&token=$token")" = 400 ] || fail "w=1 is not 400"
stop

for bind in 0.0.0.0 ::; do
  start "$bind"
  grep -q "warning: listening on $bind, not loopback: anyone who can reach this address and has the token can see and steer" out.txt ||
    fail "no warning for --bind $bind"
  stop
done

# An address this machine does not have: a clear message, no server.
if "$rubble" view run --port 0 --bind 192.0.2.1 > out.txt 2>&1; then fail "--bind 192.0.2.1 succeeded"; fi
grep -q "cannot listen on 192.0.2.1" out.txt || fail "no message for an address not ours"
echo "view command test: token, ssh line, loopback-only warning, 403, 400, Ctrl-C: ok"
