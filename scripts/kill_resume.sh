#!/usr/bin/env bash
# Kills a free-surface run with SIGKILL at random moments (also inside a checkpoint write:
# the case writes one every 5 steps) and on a full disk, resumes it each time with
# --resume, and checks that every output then equals the uninterrupted run's:
# free_surface.csv, history.csv, forces.csv, grid.pvd and checkpoint.txt byte for byte,
# summary.json to 1e-12 relative (timings aside), no temporary left behind.
#
#   scripts/kill_resume.sh [TRIALS] [SEGWAVE]    defaults: 20, build/release/cases/segwave
#
# The case is the standing-wave tank for 200 steps. A trial kills the run (and then the
# resumed runs) 1 to 3 times at uniformly random times within the run's duration, then
# lets the last resume finish. The full-disk trial (root only: a private mount namespace,
# unshare -m) runs the case on a 256 KiB tmpfs until the disk is full (exit 1, the last
# checkpoint kept), enlarges the tmpfs and resumes. Exit status 0 if every trial agrees.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
trials=${1:-20}
segwave=$(realpath "${2:-$root/build/release/cases/segwave}")
work=$(mktemp -d /tmp/segwave_kill.XXXXXX)
trap 'rm -rf "$work"' EXIT
export MPLBACKEND=Agg

tank=$root/cases/standing_wave_tank
sed -e 's/^end_time = .*/end_time = 2.26/' -e 's/^checkpoint_every = .*/checkpoint_every = 5/' \
    -e "s|^input = .*|input = \"$tank/tank_grid.toml\"|" "$tank/standing_wave_tank.toml" > "$work/case.toml"

start=$(date +%s.%N)
"$segwave" run "$work/case.toml" --out "$work/reference" > "$work/reference.log" 2>&1
duration=$(echo "$(date +%s.%N) - $start" | bc)
echo "reference: $(grep -c . "$work/reference/history.csv") history rows, ${duration} s"

# Compares a run directory with the reference; prints what differs.
same_as_reference() {
  local dir=$1 ok=0 f
  for f in free_surface.csv history.csv forces.csv grid.pvd checkpoint.txt; do
    cmp -s "$work/reference/$f" "$dir/$f" || { echo "  $f differs"; ok=1; }
  done
  /usr/bin/python3 - "$work/reference/summary.json" "$dir/summary.json" <<'EOF' || ok=1
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
def same(x, y, path):
    if isinstance(x, dict):
        keys = (set(x) | set(y)) - {"runtime_seconds", "timing", "case"}
        return all(k in x and k in y and same(x[k], y[k], path + "." + k) for k in keys)
    if isinstance(x, list):
        return len(x) == len(y) and all(same(p, q, path) for p, q in zip(x, y))
    if isinstance(x, float) or isinstance(y, float):
        if abs(x - y) <= 1e-12 * max(abs(x), abs(y)):
            return True
        print(f"  summary{path}: {x} vs {y}")
        return False
    return x == y
sys.exit(0 if same(a, b, "") else 1)
EOF
  if find "$dir" -name '.*.tmp-*' | grep -q .; then echo "  a temporary is left: $(find "$dir" -name '.*.tmp-*')"; ok=1; fi
  return $ok
}

failed=0
for ((t = 1; t <= trials; ++t)); do
  dir=$work/trial_$t
  kills=$((RANDOM % 3 + 1))
  times=()
  for ((k = 0; k < kills; ++k)); do
    at=$(echo "scale=3; $duration * $RANDOM / 32768" | bc)
    times+=("$at")
    args=(run "$work/case.toml" --out "$dir")
    [[ -f $dir/checkpoint.txt ]] && args+=(--resume "$dir/checkpoint.txt")
    "$segwave" "${args[@]}" > "$dir.log" 2>&1 &
    pid=$!
    sleep "$at"
    kill -9 "$pid" 2> /dev/null || true
    wait "$pid" 2> /dev/null || true
  done
  args=(run "$work/case.toml" --out "$dir")
  [[ -f $dir/checkpoint.txt ]] && args+=(--resume "$dir/checkpoint.txt")
  if ! "$segwave" "${args[@]}" > "$dir.log" 2>&1; then
    echo "trial $t (kills at ${times[*]} s): the resumed run failed:"; tail -3 "$dir.log"; failed=1; continue
  fi
  if same_as_reference "$dir"; then
    echo "trial $t: killed at ${times[*]} s: outputs equal the reference"
  else
    echo "trial $t: killed at ${times[*]} s: DIFFERENT"; failed=1
  fi
done

if [[ $(id -u) -eq 0 ]] && unshare -m true 2> /dev/null; then
  mkdir -p "$work/disk"
  if unshare -m bash -c '
      set -e
      mount -t tmpfs -o size=256k tmpfs "$1/disk"
      if "$2" run "$1/case.toml" --out "$1/disk/run" > "$1/full_disk.log" 2>&1; then echo "  the run did not fill the disk"; exit 1; fi
      grep -m1 "No space left on device" "$1/full_disk.log" | sed "s/^/  first run: /"
      [[ -f $1/disk/run/checkpoint.txt ]] || { echo "  no checkpoint survived"; exit 1; }
      echo "  checkpoint kept at $(grep -o "step [0-9]*" "$1/disk/run/checkpoint.txt" | head -1)"
      mount -o remount,size=64m "$1/disk"
      "$2" run "$1/case.toml" --out "$1/disk/run" --resume "$1/disk/run/checkpoint.txt" > "$1/resumed.log" 2>&1
      cp -r "$1/disk/run" "$1/full_disk_run"' _ "$work" "$segwave"; then
    if same_as_reference "$work/full_disk_run"; then echo "full disk: outputs equal the reference"
    else echo "full disk: DIFFERENT"; failed=1; fi
  else
    echo "full disk: FAILED"; cat "$work/full_disk.log" | tail -3; failed=1
  fi
else
  echo "full disk: skipped (needs root and unshare -m)"
fi
exit $failed
