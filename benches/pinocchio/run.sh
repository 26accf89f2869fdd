#!/usr/bin/env bash
# The Pinocchio comparison: Pinocchio 4.1 (PyPI's `pin` wheel: headers and
# libraries; `cmeel-eigen` for Eigen's headers) in a virtual environment under
# target/pinocchio, bench.cpp built with g++ -O3 -march=native, run on the tables and
# 1024-state cycles that `pinocchio_inputs` writes (the states of the criterion
# benchmarks). It prints Pinocchio's ns per call, to set against
# `cargo bench -p denavit-benches --bench generated` (docs/benchmarks.md).
#
#     bash benches/pinocchio/run.sh [ROBOT ...]     (default: puma560 iiwa7)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
work="$root/target/pinocchio"
robots=("${@:-puma560 iiwa7}")
mkdir -p "$work"
if [ ! -x "$work/venv/bin/python" ]; then
  python3 -m venv "$work/venv"
  "$work/venv/bin/pip" install --quiet pin==4.1.0 cmeel-eigen
fi
prefix="$("$work/venv/bin/python" -c 'import cmeel; print(cmeel.__path__[0])')/../cmeel.prefix"
prefix="$(cd "$prefix" && pwd)"
if [ ! -x "$work/bench" ] || [ "$here/bench.cpp" -nt "$work/bench" ]; then
  # Pinocchio's own interface definitions, without its precompiled instantiations:
  # every algorithm compiled here, for this CPU.
  g++ -O3 -march=native -DNDEBUG -std=c++17 -w "$here/bench.cpp" -o "$work/bench" \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS -DBOOST_FUSION_INVOKE_MAX_ARITY=12 \
    -I"$prefix/include" -I"$prefix/include/eigen3" -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" \
    -lpinocchio_default -lboost_filesystem -lboost_serialization
fi
cargo run --quiet --release -p denavit-benches --example pinocchio_inputs -- "$work" ${robots[@]}
"$work/bench" "$work" ${robots[@]}
