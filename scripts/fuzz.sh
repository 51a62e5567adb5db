#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang-14, ASan + UBSan) in
# build-fuzz/ and runs each for a bounded time: scripts/fuzz.sh [seconds per target, default 60].
# Seeds: the shipped assemblies, the bad-input corpus and the kept regression
# inputs; new corpus entries go to build-fuzz/corpus/<target>/, crashes to
# build-fuzz/crashes/<target>/ (keep each, once fixed, in tests/fuzz/regressions/<target>/).
# Needs clang-14 and libclang-rt-14-dev (not installed by scripts/setup.sh: the fuzz build is optional).
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build-fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g"
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$build" -DRAILCAR_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
fi
targets=(assembly_text measured_csv track_params set_overrides out_folder plot_inputs rerun_record)
cmake --build "$build" -j2 --target "${targets[@]/#/railcar_fuzz_}"

status=0
for t in "${targets[@]}"; do
  corpus=$build/corpus/$t crashes=$build/crashes/$t
  mkdir -p "$corpus" "$crashes"
  seeds=("$root/tests/fuzz/regressions/$t")
  case $t in
    # Regular files only: the corpus's symlink loop and directory stand-in are not inputs.
    assembly_text) mkdir -p "$build/seeds_toml" &&
      find "$root/assemblies" "$root/tests/bad_inputs" -type f -name '*.toml' -exec cp {} "$build/seeds_toml/" \; &&
      seeds+=("$build/seeds_toml") ;;
    measured_csv) mkdir -p "$build/seeds_csv" && cp "$root"/tests/bad_inputs/*.csv "$build/seeds_csv/" && seeds+=("$build/seeds_csv") ;;
    track_params) mkdir -p "$build/seeds_params" &&
      printf 'amplitude=0.01\nperiod=23.7744\n' >"$build/seeds_params/one" &&
      printf 'input=twist_roll\nshape=cusped\ncycles=3\n' >"$build/seeds_params/two" &&
      seeds+=("$build/seeds_params") ;;
    set_overrides) mkdir -p "$build/seeds_sets" &&
      printf 'body.ws.mass=1500\nparameters.KR=2e7\n' >"$build/seeds_sets/one" &&
      printf 'connector.w.damping=1e4\nsolver.speed=9\ninitial_state."ws.vertical"=-0.001\n' >"$build/seeds_sets/two" &&
      seeds+=("$build/seeds_sets") ;;
    # out_folder, plot_inputs and rerun_record: their kept inputs (tests/fuzz/regressions/<target>) are the seeds.
  esac
  echo "fuzz: $t for ${seconds}s" >&2
  # -rss_limit_mb: a fra_psd profile of 2^20 points is ~50 MB; 2 GB means a real leak or blow-up.
  if ! RAILCAR_PLUGIN_PATH=$build/lib/railcar/plugins ASAN_OPTIONS=detect_leaks=1 \
      "$build/tests/fuzz/railcar_fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$crashes/" -print_final_stats=1 "$corpus" "${seeds[@]}" 2>"$build/$t.log"; then
    echo "fuzz: $t FAILED (see $build/$t.log and $crashes/)" >&2
    status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::new_units_added|^#[0-9]+ *DONE" "$build/$t.log" >&2 || true
done
exit $status
