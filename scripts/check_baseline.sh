#!/usr/bin/env bash
# The standard suite and its gate (issue 13). Each job runs a fixed, seeded
# piece of work and `traitbench compare` judges its per-sample results
# against the committed baseline in results/baselines/<job>/ (results.csv,
# run.json, summary.csv): exit 1 when any method x trait is worse beyond
# noise (or a job's truth changed), listing what; 0 when nothing is.
#
#   scripts/check_baseline.sh TRAITBENCH [--update] [--only JOB[,JOB...]] [--keep DIR] [--jobs N]
#
# Jobs (each a few seconds to a minute on 2 cores; the whole suite well
# under 5 minutes):
#   builtin        the main job: every method on the built-in analytic leaves
#   eggplant-lw    4 eggplant-kinect leaves through the eggplant-lw pipeline
#   maranta        1 maranta-mvs plant through the mvs-ornamentals pipeline
#   dieffenbachia  1 dieffenbachia-mvs plant through the same
#   corn-tof       1 corn-tof-v3 plant from its 72 raw SR4000 views (poses off
#                  by 0.5 deg and 2 mm) through the corn-tof pipeline
#   corn-kinect    1 corn-kinect plant from its 10 raw Kinect views, likewise
#   lettuce-kinect 2 lettuce-kinect plants from 18 raw views each
#   maize-polycam  the real hand-measured maize leaves (leaf-area methods),
#                  when the data root is present ($TRAITBENCH_DATA, else
#                  ../shared/data beside the clone); skipped with a message
#                  otherwise
# --update rewrites the baselines of the jobs run (after an intended change;
# say why in the commit). --keep DIR keeps the runs (default: a temporary
# folder, removed). Exit 2 when a job could not run at all.
set -euo pipefail

usage() { sed -n '7,9p' "$0" >&2; exit 2; }
bin=${1:-}
[ -n "$bin" ] || usage
shift
[ -x "$bin" ] || { echo "check_baseline: $bin is not an executable" >&2; exit 2; }
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
here=$(cd "$(dirname "$0")/.." && pwd)
# BASELINE_DIR: where the baselines are read (and written by --update); scripts/reproduce_all.sh
# writes them elsewhere first so that no run sees a tree already changed by another.
base=${BASELINE_DIR:-$here/results/baselines}
update=0; only=""; keep=""; jobs=0
while [ $# -gt 0 ]; do
  case "$1" in
    --update) update=1; shift ;;
    --only) only="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) usage ;;
  esac
done
if [ -n "$keep" ]; then
  mkdir -p "$keep"; work=$(cd "$keep" && pwd)
else
  work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fi
data_root=${TRAITBENCH_DATA:-$here/../shared/data}

all_jobs="builtin eggplant-lw maranta dieffenbachia corn-tof corn-kinect lettuce-kinect maize-polycam"
selected() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }
for j in ${only//,/ }; do
  [[ " $all_jobs " == *" $j "* ]] || { echo "check_baseline: unknown job '$j' (known: $all_jobs)" >&2; exit 2; }
done

# Bootstrap intervals do not enter the comparison (it reads the per-sample
# rows); 200 resamples keep the summaries quick.
run_args=(--bootstrap 200 --jobs "$jobs")

job() {  # NAME: writes $work/NAME/run
  local name=$1 d=$work/$1
  rm -rf "$d"; mkdir -p "$d"
  case "$name" in
    builtin) "$bin" run --out "$d/run" "${run_args[@]}" ;;
    eggplant-lw)
      "$bin" synth --preset eggplant-kinect --count 4 --seed 3 --out "$d/data"
      "$bin" run --pipeline eggplant-lw --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    maranta)
      "$bin" synth --preset maranta-mvs --count 1 --seed 3 --out "$d/data"
      "$bin" run --pipeline mvs-ornamentals --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    dieffenbachia)
      "$bin" synth --preset dieffenbachia-mvs --count 1 --seed 3 --out "$d/data"
      "$bin" run --pipeline mvs-ornamentals --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    corn-tof)
      "$bin" synth --preset corn-tof-v3 --count 1 --seed 3 --write-views --pose-error-deg 0.5 --pose-error-m 0.002 --out "$d/data"
      "$bin" run --pipeline corn-tof --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    corn-kinect)
      "$bin" synth --preset corn-kinect --count 1 --seed 3 --write-views --pose-error-deg 0.5 --pose-error-m 0.002 --out "$d/data"
      "$bin" run --pipeline corn-kinect --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    lettuce-kinect)
      "$bin" synth --preset lettuce-kinect --count 2 --seed 3 --write-views --out "$d/data"
      "$bin" run --pipeline lettuce-kinect --dataset "$d/data" --out "$d/run" "${run_args[@]}" ;;
    maize-polycam)
      "$here/scripts/maize_polycam_dataset.sh" "$data_root" "$d/data"
      "$bin" run --dataset "$d/data" --methods 'area.*,lw.boundary_polygon,perimeter.*' --out "$d/run" "${run_args[@]}" ;;
  esac
}

status=0
summary=""
start=$SECONDS
updated=""
for name in $all_jobs; do
  selected "$name" || continue
  if [ "$name" = maize-polycam ] && [ ! -d "$data_root/real/maize-polycam-leafarea" ]; then
    echo "== $name: skipped: no real/maize-polycam-leafarea under $data_root (set TRAITBENCH_DATA)"
    summary+="  $name: skipped (no data root)"$'\n'
    continue
  fi
  t0=$SECONDS
  if ! job "$name" > "$work/$name.log" 2>&1; then
    echo "== $name: could not run:"; tail -20 "$work/$name.log"
    summary+="  $name: could not run"$'\n'
    status=2
    continue
  fi
  if [ "$update" = 1 ]; then
    # Copied into results/ only after every job ran: a job run after an
    # earlier job's new baseline landed would record a dirty tree.
    updated+=" $name"
    echo "== $name: run for the update ($((SECONDS - t0)) s)"
    summary+="  $name: updated"$'\n'
    continue
  fi
  if [ ! -f "$base/$name/results.csv" ]; then
    echo "== $name: no baseline in $base/$name: run with --update and commit it"
    summary+="  $name: no baseline"$'\n'
    status=1
    continue
  fi
  echo "== $name ($((SECONDS - t0)) s)"
  rc=0
  "$bin" compare "$base/$name" "$work/$name/run" --fail-on-truth-change || rc=$?
  if [ "$rc" = 0 ]; then
    summary+="  $name: ok"$'\n'
  else
    summary+="  $name: $([ "$rc" = 1 ] && echo worse or truth changed || echo could not compare)"$'\n'
    [ "$status" = 2 ] || status=$((rc == 1 ? 1 : 2))
  fi
done
for name in $updated; do
  dest=$base/$name
  mkdir -p "$dest"
  for f in results.csv run.json summary.csv; do
    cp "$work/$name/run/$f" "$dest/.$f.new" && mv "$dest/.$f.new" "$dest/$f"
  done
done
[ -z "$updated" ] || echo "baselines updated in $base:$updated"
echo
echo "standard suite ($((SECONDS - start)) s):"
printf '%s' "$summary"
[ "$status" = 0 ] || echo "check_baseline: see above; after an intended change: scripts/check_baseline.sh $bin --update (and say why in the commit)"
exit "$status"
