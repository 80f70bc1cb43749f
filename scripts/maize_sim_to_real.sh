#!/usr/bin/env bash
# The sim-to-real check of results/maize-sim-to-real/ (issue 14, point 4):
# the real maize leaf-area set (scripts/maize_polycam_dataset.sh) against its
# synthetic twin (results/maize-sim-to-real/maize-polycam-twin.yaml), with
# `traitbench twin`, twice: the real design (4 plants) and a larger twin (24
# plants) whose own ranking is decided.
#   scripts/maize_sim_to_real.sh TRAITBENCH DATA_ROOT [OUT]
# OUT defaults to results/maize-sim-to-real. Run it at a clean commit: the
# reports record it.
set -euo pipefail
tb=${1:?usage: maize_sim_to_real.sh TRAITBENCH DATA_ROOT [OUT]}
root=${2:?usage: maize_sim_to_real.sh TRAITBENCH DATA_ROOT [OUT]}
here=$(cd "$(dirname "$0")/.." && pwd)
out=${3:-$here/results/maize-sim-to-real}
crop=$here/results/maize-sim-to-real/maize-polycam-twin.yaml
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
"$here/scripts/maize_polycam_dataset.sh" "$root" "$data/maize"
rm -rf "$out/same-design" "$out/large-twin"
"$tb" twin --real "$data/maize" --crop "$crop" --trait leaf_area --count 4 --out "$out/same-design"
"$tb" twin --real "$data/maize" --crop "$crop" --trait leaf_area --count 24 --out "$out/large-twin"
