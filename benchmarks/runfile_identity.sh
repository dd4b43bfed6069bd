#!/usr/bin/env bash
# Are two builds' run files the same? (issue 12's done-when; results in
# benchmarks/results/runfile_identity.txt.) For each of OLD_BIN and NEW_BIN, folders holding
# a `squirmers` command (and its `squirmers-run`): the README run (examples/quick.toml), the
# same run killed with SIGKILL after 10 s and resumed, and a 2 x 2 scan of 8 squirmers
# (benchmarks/scenes/identity/scan.toml); then every run file of OLD against NEW, and NEW's
# resumed run against its uninterrupted one, with benchmarks/runfile_compare.py.
#   bash benchmarks/runfile_identity.sh OLD_BIN NEW_BIN WORK_DIR
set -uo pipefail
old=$1 new=$2 work=$3
here=$(cd "$(dirname "$0")/.." && pwd)
export OMP_NUM_THREADS=1
run_set() {  # BIN OUT
  mkdir -p "$2"
  "$1/squirmers" run "$here/examples/quick.toml" -o "$2/quick.h5" --force -q
  "$1/squirmers" run "$here/examples/quick.toml" -o "$2/resumed.h5" --force -q &
  local pid=$!
  sleep 10; kill -9 $pid; wait $pid 2>/dev/null
  python -c "import h5py, sys; f = h5py.File(sys.argv[1], 'r'); \
print('killed at frame', len(f['observables/min_gap/time']))" "$2/resumed.h5"
  "$1/squirmers" run --resume "$2/resumed.h5" -q
  "$1/squirmers" scan "$here/benchmarks/scenes/identity/scan.toml" -o "$2/scan" --workers 1 --no-plots
}
run_set "$old" "$work/old"
run_set "$new" "$work/new"
status=0
cd "$work/old"
for f in quick.h5 resumed.h5 scan/runs/*.h5; do
  python "$here/benchmarks/runfile_compare.py" "$work/old/$f" "$work/new/$f" || status=1
done
python "$here/benchmarks/runfile_compare.py" "$work/new/quick.h5" "$work/new/resumed.h5" || status=1
exit $status
