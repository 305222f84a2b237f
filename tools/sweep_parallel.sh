#!/bin/sh
# A sweep in N shards under GNU parallel, then merged: the recipe of
# docs/scaling.md, runnable as is.
#   tools/sweep_parallel.sh ADRC N JOBS OUT_DIR SCENARIO [adrc sweep options...]
# Each shard runs single-threaded (-j 1; parallel supplies the concurrency);
# --joblog and --resume make a re-run after a crash skip the shards already
# done. The merged table is OUT_DIR/merged.json (and .csv).
set -eu
if [ $# -lt 5 ]; then
  echo "usage: $0 ADRC N JOBS OUT_DIR SCENARIO [adrc sweep options...]" >&2
  exit 2
fi
adrc=$1 n=$2 jobs=$3 out=$4 scenario=$5
shift 5
study=${ADRC_STUDY:-sweep}
case $study in
  sweep) table=--json ;;
  robust) table=--table ;;
  *) echo "$0: ADRC_STUDY=$study: expected sweep or robust" >&2; exit 2 ;;
esac
mkdir -p "$out"
last=$((n - 1))
# {} is the shard index; --quote passes every argument to adrc as is (no shell).
parallel --will-cite --quote --jobs "$jobs" --joblog "$out/joblog.txt" --resume --halt now,fail=1 \
  "$adrc" "$study" "$scenario" "$@" -j 1 -q --shard "{}/$n" "$table" "$out/shard{}.json" \
  ::: $(seq 0 "$last")
files=""
for k in $(seq 0 "$last"); do files="$files $out/shard$k.json"; done
# shellcheck disable=SC2086
"$adrc" merge $files --json "$out/merged.json" --csv "$out/merged.csv"
