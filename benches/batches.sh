#!/usr/bin/env bash
# The batches against their loops (docs/benchmarks.md, Batches): R runs (default 3) of
# the generated bench's batch filter, each into its own criterion directory, the default
# x86-64 target and `-C target-cpu=native` taking turns, so that a slow spell of a shared
# machine falls on both; then one table per target, each benchmark at its fastest run:
#
#     bash benches/batches.sh            # writes target/batches/{default,native}.md
set -euo pipefail
cd "$(dirname "$0")/.."
R=${R:-3}
filter='^[a-z0-9]+/(fk|jacobian|inverse_dynamics)(_many|_loop)?/generated(_f32)?$'
out=$PWD/target/batches
rm -rf "$out" && mkdir -p "$out"
# The bench binary of each target (cargo prints its path).
binary() {
  "$@" cargo bench -p denavit-benches --bench generated --no-run --message-format=json \
    | grep -o '"executable":"[^"]*"' | tail -1 | sed 's/"executable":"\(.*\)"/\1/'
}
default=$(binary env)
native=$(binary env RUSTFLAGS="-C target-cpu=native" CARGO_TARGET_DIR="$PWD/target/native")
cd benches
for r in $(seq 1 "$R"); do
  for target in default native; do
    bin=${!target}
    CRITERION_HOME="$out/$target-$r" "$bin" --bench --warm-up-time 1 --measurement-time 2 --noplot "$filter" > "$out/$target-$r.log"
  done
done
cd ..
for target in default native; do
  dirs=()
  for r in $(seq 1 "$R"); do dirs+=(--criterion "$out/$target-$r"); done
  cargo run -q -p denavit-bench-report -- "${dirs[@]}" --out "$out/$target" --table "$out/$target.md" > /dev/null
  sed -n '/`fk` loop/,/is the loop/p' "$out/$target.md"
done
