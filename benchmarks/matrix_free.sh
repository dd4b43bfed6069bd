#!/usr/bin/env bash
# benchmarks/results/matrix_free.txt: one process per (N, solver, tolerances); see the header
# of benchmarks/matrix_free.cpp. Run from the repository root after building build/cpp with
# -DSQUIRMERS_BENCHMARKS=ON.
set -euo pipefail
B=build/cpp/matrix_free
export OMP_NUM_THREADS=1
for n in 64 216 343 512; do $B $n dense 0.1 1e-6 1e-10 3; done
for n in 64 216 343 512 4096; do $B $n matrix-free 0.1 1e-6 1e-10 3; $B $n matrix-free 0.1 1e-4 1e-6 3; done
$B 32768 matrix-free 0.1 1e-4 1e-6 1
