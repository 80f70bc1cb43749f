#!/usr/bin/env bash
# Runtime regressions of the Google Benchmarks, judged by Google Benchmark's
# own compare.py (Debian libbenchmark-tools): per benchmark the time change
# and a two-sided Mann-Whitney U test over the repetitions, so that one noisy
# run is not read as a regression. Documented in the README; not a CI gate
# (shared machines are too noisy for that).
#
#   scripts/bench_compare.sh OLD NEW [--filter REGEX] [--repetitions N] [--out DIR]
#
# OLD and NEW are either two benchmark JSON files (--benchmark_out of
# tb_bench) or two tb_bench binaries (e.g. one built from the baseline
# commit in another folder): binaries are run here, one after the other,
# with the same filter and repetitions (default 9, at least the 9 the U test
# needs to say anything), their JSON kept in --out (default a temporary
# folder). Exit status: compare.py's (0 unless it failed to run).
set -euo pipefail

usage() { sed -n '8,16p' "$0" >&2; exit 2; }
[ $# -ge 2 ] || usage
old="$1"; new="$2"; shift 2
filter="."; reps=9; out=""
while [ $# -gt 0 ]; do
  case "$1" in
    --filter) filter="$2"; shift 2 ;;
    --repetitions) reps="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    *) usage ;;
  esac
done

compare=/usr/share/benchmark/compare.py
[ -f "$compare" ] || { echo "bench_compare: $compare not found: install Debian's libbenchmark-tools" >&2; exit 2; }
# compare.py needs SciPy: Debian's python3 has it (python3-scipy); a python3
# earlier on PATH (pyenv, a virtual env) may not.
py=python3
if [ -x /usr/bin/python3 ] && /usr/bin/python3 -c 'import scipy' 2>/dev/null; then py=/usr/bin/python3; fi
"$py" -c 'import scipy' 2>/dev/null || { echo "bench_compare: $py has no scipy: install python3-scipy" >&2; exit 2; }

[ -n "$out" ] || out="$(mktemp -d)"
mkdir -p "$out"

as_json() {  # FILE_OR_BINARY NAME -> path of a JSON file
  local x="$1" name="$2"
  if [ -f "$x" ] && [ ! -x "$x" ]; then echo "$x"; return; fi
  [ -x "$x" ] || { echo "bench_compare: $x is neither a JSON file nor an executable" >&2; exit 2; }
  "$x" --benchmark_filter="$filter" --benchmark_repetitions="$reps" \
       --benchmark_out="$out/$name.json" --benchmark_out_format=json >&2
  echo "$out/$name.json"
}

old_json="$(as_json "$old" old)"
new_json="$(as_json "$new" new)"
echo "bench_compare: $old_json -> $new_json (U test over the repetitions; * marks p < 0.05)"
exec "$py" "$compare" -a benchmarks "$old_json" "$new_json"
