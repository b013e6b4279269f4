#!/usr/bin/env bash
# Builds the libFuzzer target of the ril_interpreter core and fuzzes it (docs/fuzzing.md).
set -euo pipefail

usage() {
  cat <<'EOF'
Usage: bash scripts/fuzz.sh [SECONDS] [LIBFUZZER_FLAG...]

Builds fuzz_build/fuzz_interpreter (clang++, libFuzzer + ASan + UBSan) from the ROS-free core
of src/ril_interpreter, then fuzzes it for SECONDS (default 600) on fuzz_build/corpus, a
working copy of the seed corpus src/ril_interpreter/fuzz/corpus (the seeds are never written
to). Further arguments are passed to libFuzzer, e.g. -jobs=2 or -dict=FILE.

Crash, leak and timeout inputs go to fuzz_build/artifacts/, the log to fuzz_build/fuzz.log.
Exits non-zero when the build fails or libFuzzer finds a crash, leak, timeout or OOM.

Environment: CXX      compiler (default clang++)
             RIL_LEXICON  lexicon to load (default src/ril_interpreter/config/lexicon.yaml)
EOF
}

if [[ "${1:-}" == "-h" || "${1:-}" == "--help" ]]; then
  usage
  exit 0
fi
seconds="${1:-600}"
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]]; then
  echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2
  usage >&2
  exit 2
fi
shift $(( $# > 0 ? 1 : 0 ))

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pkg="$root/src/ril_interpreter"
out="$root/fuzz_build"
bin="$out/fuzz_interpreter"
work="$out/corpus"
mkdir -p "$out/artifacts" "$work"

core=(types text lexicon ril_reader english_reader interpreter topological_map format)
sources=("$pkg/fuzz/fuzz_interpreter.cpp")
for name in "${core[@]}"; do sources+=("$pkg/src/$name.cpp"); done

echo "fuzz.sh: building $bin"
"${CXX:-clang++}" -std=c++17 -g -O1 -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined -I"$pkg/include" \
  -DRIL_FUZZ_LEXICON="\"$pkg/config/lexicon.yaml\"" \
  "${sources[@]}" -lyaml-cpp -o "$bin"

cp "$pkg"/fuzz/corpus/* "$work"/

echo "fuzz.sh: fuzzing for ${seconds} s on $work"
set +e
ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}" \
UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}" \
  "$bin" -max_total_time="$seconds" -max_len=4096 -timeout=5 -rss_limit_mb=2048 \
  -detect_leaks=1 -print_final_stats=1 -artifact_prefix="$out/artifacts/" \
  "$@" "$work" 2>&1 | tee "$out/fuzz.log"
status=${PIPESTATUS[0]}
set -e

if (( status != 0 )); then
  echo "fuzz.sh: libFuzzer exited with status $status; see $out/artifacts/ and $out/fuzz.log" >&2
  exit "$status"
fi
echo "fuzz.sh: no crash, leak or timeout in ${seconds} s; corpus: $(ls "$work" | wc -l) files"
