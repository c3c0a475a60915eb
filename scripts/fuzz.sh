#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ for a given time each, one after the other, at the
# lowest priority (the machine is shared):
#
#   scripts/fuzz.sh TARGET SECONDS     TARGET: deck, restart, toml_input, checkpoint,
#                                      case_readers (the free-surface, steady, linear and
#                                      algebraic case readers), toml_unguarded (toml++
#                                      without the guard, for comparison)
#   scripts/fuzz.sh all SECONDS        the five readers
#
# Builds the preset `fuzz` (clang, ASan + UBSan, assertions on) when needed, makes each
# target's seed corpus from the project's cases and test data (restart files and
# checkpoints by running the cases' grids and a few steps of the standing-wave tank),
# and fuzzes in fork mode so that a run continues past a finding. Per target it writes
# build/fuzz/runs/TARGET/{corpus,findings,log.txt} and prints the executions, the corpus
# size and the findings. A finding is a file in findings/ (crash-*, leak-*, oom-*,
# timeout-*); reproduce it with build/fuzz/fuzz/fuzz_TARGET FILE.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build/fuzz
targets=(deck restart toml_input checkpoint case_readers)

usage() { echo "usage: scripts/fuzz.sh {${targets[*]// /|}|all} SECONDS" >&2; exit 2; }
[[ $# -eq 2 && $2 =~ ^[0-9]+$ ]] || usage
if [[ $1 == all ]]; then run=("${targets[@]}"); else run=("$1"); fi
for t in "${run[@]}"; do [[ " ${targets[*]} toml_unguarded " == *" $t "* ]] || usage; done

if [[ ! -x $build/fuzz/fuzz_${run[0]} || ! -x $build/cases/segwave ]]; then
  (cd "$root" && cmake --preset fuzz >/dev/null && nice -n 19 cmake --build --preset fuzz -j2)
fi
segwave=$build/cases/segwave

# Seed files of a target, one path a line.
seeds() {
  case $1 in
    deck) find "$root/cases" "$root/tests/data" "$root/tests/bad_input/deck" -name '*.inp' ;;
    toml_input | toml_unguarded) find "$root/cases" "$root/tests/bad_input" -name '*.toml' ;;
    case_readers)
      # Not the cases that build a grid from [body_grid] (1 to 15 s a read here, in the
      # builder): their tables are the other cases' and the bad-input files'.
      find "$root/cases" -name '*.toml' -exec grep -L '^\[body_grid\]' {} +
      find "$root/tests/bad_input"/{free_surface,body_grid,steady,linear,algebraic} -name '*.toml' ;;
    restart)
      local dir=$build/seeds/restart
      if [[ ! -d $dir ]]; then
        mkdir -p "$dir"
        for input in cases/mesh1/mesh1.inp cases/quarter_annulus/quarter_annulus.toml \
                     cases/standing_wave_tank/tank_grid.toml cases/c_grid_foil/c_grid_foil.inp; do
          local name; name=$(basename "${input%.*}")
          nice -n 19 "$segwave" grid "$root/$input" --out "$build/seeds/run_$name" > "$build/seeds/run_$name.log" 2>&1
          cp "$build/seeds/run_$name/restart.sgw" "$dir/$name.sgw"
        done
      fi
      find "$dir" "$root/tests/bad_input/restart" -type f ;;
    checkpoint)
      local dir=$build/seeds/checkpoint
      if [[ ! -d $dir ]]; then
        mkdir -p "$dir" "$build/seeds/tank"
        cp "$root/cases/standing_wave_tank/tank_grid.toml" "$build/seeds/tank/"
        sed -e 's/^end_time = .*/end_time = 0.0565/' -e 's/^checkpoint_every = .*/checkpoint_every = 1/' \
          "$root/cases/standing_wave_tank/standing_wave_tank.toml" > "$build/seeds/tank/tank.toml"
        nice -n 19 "$segwave" run "$build/seeds/tank/tank.toml" --out "$build/seeds/tank/out" > "$build/seeds/tank.log" 2>&1
        cp "$build/seeds/tank/out/checkpoint.txt" "$dir/tank.txt"
      fi
      find "$dir" -type f ;;
  esac
}

for t in "${run[@]}"; do
  out=$build/runs/$t
  mkdir -p "$out/corpus" "$out/findings"
  # Named by their path (the cases share names such as unknown_key.toml).
  while read -r f; do rel=${f#"$root"/}; cp "$f" "$out/corpus/seed_${rel//\//_}"; done < <(seeds "$t")
  echo "== $t: $(ls "$out/corpus" | wc -l) corpus files, $2 s"
  (cd "$out" && nice -n 19 "$build/fuzz/fuzz_$t" -max_total_time="$2" -fork=1 -ignore_crashes=1 \
     -ignore_timeouts=1 -ignore_ooms=1 -timeout=30 -rss_limit_mb=2048 -print_final_stats=1 \
     -artifact_prefix="$out/findings/" "$out/corpus" > "$out/log.txt" 2>&1) || true
  grep -E '^#[0-9]+' "$out/log.txt" | tail -1 || true
  echo "   corpus $(ls "$out/corpus" | wc -l) files; findings: $(ls "$out/findings" | wc -l)"
  ls "$out/findings" | sed 's/^/     /'
done
