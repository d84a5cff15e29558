#!/usr/bin/env bash
# Checks `ecg chat` on a real terminal: starts it in a detached tmux session, types a
# command, waits for the reply, recalls the line with the up arrow (libedit history),
# sends it again, switches to Spanish and types accented words, then quits, capturing the
# pane at each step.
#
#   tools/tmux_chat_check.sh [ECG]      (default: build/bin/ecg; VERBOSE=1 prints the pane)
#
# Exit status: 0 when every check passed, 1 when one failed (the pane is printed), 77 when
# tmux is not installed (ctest reads 77 as "skipped").
set -euo pipefail

ecg=${1:-build/bin/ecg}
if ! command -v tmux >/dev/null 2>&1; then
  echo "tmux_chat_check: tmux is not installed; skipped"
  exit 77
fi
if [ ! -x "$ecg" ]; then
  echo "tmux_chat_check: no executable $ecg" >&2
  exit 1
fi
ecg=$(cd "$(dirname "$ecg")" && pwd)/$(basename "$ecg")

# A private tmux server (its own socket), so the user's sessions are never touched.
socket="construe-chat-check-$$"
session=chat
tmx() { tmux -L "$socket" "$@"; }
cleanup() { tmx kill-server 2>/dev/null || true; }
trap cleanup EXIT

pane() { tmx capture-pane -p -t "$session" 2>/dev/null; }
fail() {
  echo "tmux_chat_check: FAILED: $1" >&2
  echo "--- pane ---" >&2
  pane >&2 || true
  exit 1
}
# Waits until the pane shows the fixed string $1 at least $2 times (default 1), or fails.
wait_for() {
  local want=$1 count=${2:-1}
  for _ in $(seq 1 100); do
    if [ "$(pane | grep -cF -- "$want" || true)" -ge "$count" ]; then return 0; fi
    sleep 0.1
  done
  fail "waited for '$want' (x$count)"
}

# UTF-8 so that libedit reads the Spanish letters; a wide pane so that no line wraps.
# The pane stays after ecg exits, so that its last words can be read.
tmx new-session -d -s "$session" -x 160 -y 50 "env LANG=C.UTF-8 LC_ALL=C.UTF-8 TERM=xterm $ecg chat"
tmx set-option -t "$session" remain-on-exit on >/dev/null
wait_for ":help lists the commands"
wait_for "you:"  # the prompt (the pane drops its trailing space)

tmx send-keys -t "$session" -l "Robot1, push the blue box East!"
tmx send-keys -t "$session" Enter
wait_for "robot1: OK, I pushed the blue box 1.0 m east."

# History: the up arrow brings the line back; Enter runs it again.
tmx send-keys -t "$session" Up
wait_for "you: Robot1, push the blue box East!" 2
tmx send-keys -t "$session" Enter
wait_for "robot1: OK, I pushed the blue box 1.0 m east." 2

# A bad turn keeps the session going.
tmx send-keys -t "$session" -l "Robot1, fly to the blue box!"
tmx send-keys -t "$session" Enter
wait_for "robot1: Sorry, I don't know the word 'fly'."

tmx send-keys -t "$session" -l ":lang es"
tmx send-keys -t "$session" Enter
wait_for "Ahora hablo español"
tmx send-keys -t "$session" -l "dónde está la caja azul?"
tmx send-keys -t "$session" Enter
wait_for "robot1: La caja azul está en (5,0; 2,0)."

tmx send-keys -t "$session" -l ":quit"
tmx send-keys -t "$session" Enter
wait_for "Adiós."
# ecg has exited: the pane is dead.
for _ in $(seq 1 50); do
  [ "$(tmx display-message -p -t "$session" '#{pane_dead}')" = 1 ] && break
  sleep 0.1
done
[ "$(tmx display-message -p -t "$session" '#{pane_dead}')" = 1 ] || fail "ecg chat is still running after :quit"
if [ "${VERBOSE:-0}" = 1 ]; then pane | sed '/^$/d'; fi
echo "tmux_chat_check: ok (reply, history recall, bad turn, Spanish input, quit)"
