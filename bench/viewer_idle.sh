#!/usr/bin/env bash
# Idle CPU of the viewer: starts `lightlab` under its own Xvfb, lets it settle,
# then measures the CPU time (user + system, from /proc/PID/stat) it uses in
# 10 s with no input at all. A measurement, not a test: it prints the figure.
#
#   bench/viewer_idle.sh [path/to/lightlab] [seconds]
#
# Needs Xvfb. Uses a throwaway HOME and config folder, so your own settings
# and last scene are neither read nor changed.
set -euo pipefail

lightlab=${1:-build/app/lightlab}
seconds=${2:-10}
settle=2

if ! command -v Xvfb >/dev/null; then
  echo "viewer_idle: Xvfb is not installed (scripts/install-deps.sh)" >&2
  exit 1
fi
tmp=$(mktemp -d)
xvfb_pid=""
viewer_pid=""
cleanup() {
  [ -n "$viewer_pid" ] && kill "$viewer_pid" 2>/dev/null && wait "$viewer_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null && wait "$xvfb_pid" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT

exec 3>"$tmp/display"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp -noreset >/dev/null 2>&1 &
xvfb_pid=$!
exec 3>&-
for _ in $(seq 50); do
  [ -s "$tmp/display" ] && break
  sleep 0.1
done
display=":$(tr -d '\n' <"$tmp/display")"

mkdir -p "$tmp/home"
DISPLAY=$display HOME=$tmp/home XDG_CONFIG_HOME=$tmp/config "$lightlab" >/dev/null 2>&1 &
viewer_pid=$!
sleep "$settle"

ticks_per_second=$(getconf CLK_TCK)
cpu_ticks() { awk '{ print $14 + $15 }' "/proc/$viewer_pid/stat"; }  # utime + stime
before=$(cpu_ticks)
sleep "$seconds"
after=$(cpu_ticks)

awk -v t=$((after - before)) -v hz="$ticks_per_second" -v s="$seconds" 'BEGIN {
  cpu = t / hz
  printf "viewer idle: %.2f CPU seconds in %d s = %.2f%% of one core\n", cpu, s, 100 * cpu / s
}'
