#!/usr/bin/env bash
# The long runs of docs/validation.md: 10 000 steps of a free-surface case at the lowest
# priority, then its figures and a scan of every file written for non-finite numbers
# (scripts/long_run_check.py).
#
#   scripts/long_run.sh tank OUT        the standing-wave tank, dt = T/100, 10 000 steps
#                                       (t = 113 s, 95.6 periods)
#   scripts/long_run.sh hydrofoil OUT   the translating hydrofoil at [body_grid] level 0
#                                       (151 stations, dt = 0.02228 s), 10 000 steps (t = 222.8 s)
#
# Fields every 500 steps, checkpoints every 1000. The run's log is OUT.log.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
segwave=${SEGWAVE:-$root/build/release/cases/segwave}
[[ $# -eq 2 ]] || { echo "usage: scripts/long_run.sh {tank|hydrofoil} OUT" >&2; exit 2; }
common=(--set free_surface.output_every=500 --set free_surface.checkpoint_every=1000)
case $1 in
  tank) args=("$root/cases/standing_wave_tank/standing_wave_tank.toml" --set free_surface.end_time=112.999) ;;
  hydrofoil) args=("$root/cases/translating_hydrofoil/translating_hydrofoil.toml" --set body_grid.level=0
                   --set free_surface.end_time=222.8) ;;
  *) echo "usage: scripts/long_run.sh {tank|hydrofoil} OUT" >&2; exit 2 ;;
esac
rm -rf "$2"
status=0
/usr/bin/time -f "wall %e s, user %U s, max RSS %M kB" nice -n 19 "$segwave" run "${args[@]}" "${common[@]}" \
  --out "$2" > "$2.log" 2>&1 || status=$?
tail -1 "$2.log"
echo "segwave exit status $status"
/usr/bin/python3 "$root/scripts/long_run_check.py" "$2"
