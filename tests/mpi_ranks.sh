#!/usr/bin/env bash
# The hybrid MPI variant under mpirun: `mps check` on a small scene at 1, 2, 3 and 4 ranks
# (oversubscribed on a small machine), the 1-rank result equal to nlist_hwy's bit for bit, and
# a broken kernel caught at 2 ranks, and a rank that dies mid-run ending the whole job with a
# message instead of a hang.
# Usage: tests/mpi_ranks.sh BUILD_DIR
set -uo pipefail
mps="$1/mps"
export MPS_NO_PROGRESS=1
# Open MPI refuses root unless told (containers and CI machines run as root).
if [ "$(id -u)" = 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
# Deterministic cuts (by particle counts), so that a rerun repeats the checksums.
export MPS_MPI_BALANCE=count
failed=0
fail() { echo "FAIL: $*"; failed=1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

check() {  # check RANKS [mps check options...]
  local ranks=$1
  shift
  # A timeout, so that a deadlocked exchange fails the test instead of hanging it.
  if timeout 300 mpirun --oversubscribe -np "$ranks" "$mps" check --scene hydrostatic --steps 20 \
      --variants nlist_hwy_mpi --tunings default --threads 1,2 "$@" > "$out/check$ranks.txt" 2>&1; then
    echo "ranks $ranks: $(tail -1 "$out/check$ranks.txt")"
  else
    cat "$out/check$ranks.txt"
    fail "mps check at $ranks ranks"
  fi
}
check 1  # every target this CPU runs
best=$(awk -F'[@/]' '/^nlist_hwy_mpi@/ {print $2; exit}' "$out/check1.txt")
for ranks in 2 3 4; do check "$ranks" --isa "$best"; done
# One rank is nlist_hwy itself: the same final state, bit for bit (the checksum column).
single=$(timeout 300 "$mps" check --scene hydrostatic --steps 20 --variants nlist_hwy \
  --tunings default --threads 1 --isa "$best" 2>&1 | awk '/^nlist_hwy@/ {print $6; exit}')
one=$(awk '/^nlist_hwy_mpi@/ {print $6; exit}' "$out/check1.txt")
if [ -z "$single" ] || [ "$single" != "$one" ]; then
  fail "1 rank: checksum $one, nlist_hwy's $single"
else
  echo "1 rank: checksum $one, the same as nlist_hwy's at $best"
fi
# Within a job the checksum does not depend on the thread count or target (each rank's
# variant gives the same bits at any thread count).
for ranks in 1 2 3 4; do
  sums=$(awk '/^nlist_hwy_mpi@/ {print $6}' "$out/check$ranks.txt" | sort -u | wc -l)
  [ "$sums" = 1 ] || fail "ranks $ranks: $sums different checksums across threads and targets"
done

# A broken kernel inside the ranks is caught at 2 ranks as at one (MPS_INJECT_FAULT=drop_lane).
if timeout 300 mpirun --oversubscribe -np 2 -x MPS_INJECT_FAULT=drop_lane "$mps" check \
    --scene hydrostatic --steps 20 --variants nlist_hwy_mpi --tunings default --threads 1 \
    --isa "$best" > "$out/broken.txt" 2>&1; then
  fail "a dropped SIMD lane passed mps check at 2 ranks"
elif ! grep -q "FAIL" "$out/broken.txt"; then
  cat "$out/broken.txt"
  fail "mps check failed at 2 ranks with a dropped lane, but flagged no row"
else
  echo "a dropped lane at 2 ranks: $(grep -c FAIL "$out/broken.txt") row(s) FAIL, as they must"
fi

# A rank that exits mid-run (MPS_INJECT_FAULT=rank_exit: the last rank at step 3) ends the job:
# non-zero, within the timeout, and mpirun says which process.
start=$SECONDS
timeout 120 mpirun --oversubscribe -np 2 -x MPS_INJECT_FAULT=rank_exit "$mps" run \
  --scene hydrostatic --steps 50 --variant nlist_hwy_mpi --threads 1 > "$out/dies.txt" 2>&1
code=$?
if [ "$code" = 0 ]; then
  fail "a rank died and the job still exited 0"
elif [ "$code" = 124 ]; then
  fail "a rank died and the job hung (killed by the timeout)"
elif ! grep -q "exiting at step 3" "$out/dies.txt" || ! grep -qi "exited\|abort" "$out/dies.txt"; then
  cat "$out/dies.txt"
  fail "a rank died: exit $code, but no message naming it"
else
  echo "a dying rank ended the job in $((SECONDS - start)) s with exit $code:"
  grep -i "exiting at step\|exited on signal\|exited with\|non-zero" "$out/dies.txt" | head -3
fi
exit $failed
