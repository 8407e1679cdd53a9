#!/bin/sh
# Build and run the libFuzzer target for lib/asterix (tests/fuzz/asterix_fuzz.cpp) with
# Debian's clang (-fsanitize=fuzzer,address,undefined), seeded from tests/data/asterix.
# Single process (one core). Prints the number of executions and of crashes found.
#
# Environment (all optional):
#   RUNS=10000000      stop after this many executions (libFuzzer -runs)
#   MAX_TIME=0         also stop after this many seconds (libFuzzer -max_total_time; 0 = none)
#   MAX_LEN=4096       longest input tried (libFuzzer -max_len)
#   OUT=<repo>/build-fuzz   build and work directory (binaries, corpus, crash artifacts)
#   CXX=clang++-14     compiler (falls back to clang++)
set -eu

ROOT=$(cd "$(dirname "$0")/../.." && pwd)
OUT=${OUT:-$ROOT/build-fuzz}
RUNS=${RUNS:-10000000}
MAX_TIME=${MAX_TIME:-0}
MAX_LEN=${MAX_LEN:-4096}
if [ -z "${CXX:-}" ]; then
  if command -v clang++-14 >/dev/null 2>&1; then CXX=clang++-14; else CXX=clang++; fi
fi

mkdir -p "$OUT/seeds" "$OUT/corpus" "$OUT/artifacts"
LIB_SRC=$(ls "$ROOT"/lib/asterix/*.cpp)

echo "== building asterix_fuzz with $CXX"
# shellcheck disable=SC2086
"$CXX" -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$ROOT/lib" $LIB_SRC "$ROOT/tests/fuzz/asterix_fuzz.cpp" -o "$OUT/asterix_fuzz"
# shellcheck disable=SC2086
"$CXX" -std=c++20 -O1 -I"$ROOT/lib" $LIB_SRC "$ROOT/tests/fuzz/make_corpus.cpp" -o "$OUT/make_corpus"

echo "== seeding from $ROOT/tests/data/asterix"
rm -f "$OUT"/seeds/*
"$OUT/make_corpus" "$OUT/seeds" "$ROOT"/tests/data/asterix/*.gps "$ROOT"/tests/data/asterix/*.pcap \
  "$ROOT"/tests/data/asterix/*.ast

echo "== fuzzing: runs=$RUNS max_total_time=$MAX_TIME max_len=$MAX_LEN"
LOG="$OUT/fuzz.log"
set +e
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
"$OUT/asterix_fuzz" -runs="$RUNS" -max_total_time="$MAX_TIME" -max_len="$MAX_LEN" \
  -print_final_stats=1 -artifact_prefix="$OUT/artifacts/" \
  "$OUT/corpus" "$OUT/seeds" >"$LOG" 2>&1
STATUS=$?
set -e

EXECS=$(sed -n 's/^stat::number_of_executed_units: *//p' "$LOG" | tail -n 1)
CRASHES=$(find "$OUT/artifacts" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
tail -n 12 "$LOG"
echo "== executions: ${EXECS:-unknown}"
echo "== crashes (artifacts in $OUT/artifacts): $CRASHES"
echo "== libFuzzer exit status: $STATUS (log: $LOG)"
[ "$STATUS" -eq 0 ] && [ "$CRASHES" -eq 0 ]
