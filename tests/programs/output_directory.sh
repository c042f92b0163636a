#!/bin/bash
# The output directory:
# 1. a rerun removes what an earlier run recorded in .mbshell-outputs (a
#    stale branch and shape that the new run would not write), says so, and
#    keeps every file the earlier run did not record, whatever its name
#    (shape-notes.csv matches the outputs' pattern shape-*.csv); a directory
#    with outputs but no record is refused and left as it is;
# 2. under mpirun -np 2 the serial static study runs once: one line per
#    branch in the log, and the same files as on one rank;
# 3. a file that cannot be written (parameters.prm a link to /dev/full, a
#    full disk) is an error naming the file, not a silent exit 0.
set -u
exe=$1; prm=$2; dir=$3
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
sed "s#Directory *= .*#Directory = one#" "$prm" > one.prm
grep -q "Directory = one" one.prm || fail "test setup: no Output/Directory in $prm"
"$exe" one.prm > one.log 2>&1 || { cat one.log; fail "first run"; }
[ -s one/.mbshell-outputs ] || fail "the run recorded no outputs"
for f in one/*; do
  grep -qx "${f#one/}" one/.mbshell-outputs || fail "${f#one/} written but not recorded"
done
# Outputs of an earlier run that this one would not write again.
echo stale > one/branch-dimple-stale.csv
echo stale > one/shape-dimple-stale-7.csv
printf 'branch-dimple-stale.csv\nshape-dimple-stale-7.csv\n../outside.txt\n' >> one/.mbshell-outputs
echo mine > one/notes.txt
echo mine > one/shape-notes.csv
echo mine > outside.txt
"$exe" one.prm > rerun.log 2>&1 || { cat rerun.log; fail "rerun"; }
grep -q "removed .* outputs an earlier run recorded in one/.mbshell-outputs" rerun.log || { cat rerun.log; fail "no note on the removed outputs"; }
[ -e one/branch-dimple-stale.csv ] && fail "a stale branch stayed"
[ -e one/shape-dimple-stale-7.csv ] && fail "a stale shape stayed"
[ "$(cat one/notes.txt)" = mine ] || fail "a file the run did not record was removed"
[ "$(cat one/shape-notes.csv)" = mine ] || fail "a file named like an output but not recorded was removed"
rm one/shape-notes.csv # not the program's: left out of the comparisons below
[ "$(cat outside.txt)" = mine ] || fail "a record reached outside its directory"
echo "rerun: recorded outputs removed, other files kept"

# Outputs with no record (the record deleted): refused, nothing touched.
rm one/.mbshell-outputs
before=$(ls one | sort)
"$exe" one.prm > unrecorded.log 2>&1; status=$?
[ $status -eq 1 ] || { cat unrecorded.log; fail "exit status $status beside unrecorded outputs, not 1"; }
grep -q "holds .* outputs .* with no record of the run that wrote them" unrecorded.log || { cat unrecorded.log; fail "no reason given"; }
[ "$(ls one | sort)" = "$before" ] || fail "the refused run changed the directory"
echo "unrecorded outputs: $(cat unrecorded.log)"

sed "s#Directory *= .*#Directory = two#" "$prm" > two.prm
mpirun -np 2 "$exe" two.prm > two.log 2>&1 || { cat two.log; fail "two ranks"; }
grep -q "rank 0 runs the study" two.log || { cat two.log; fail "no note on the serial study"; }
for b in $(grep -o "^branch [^ ]*" one.log | cut -d' ' -f2); do
  [ "$(grep -c "^branch $b " two.log)" -eq 1 ] || { cat two.log; fail "branch $b reported $(grep -c "^branch $b " two.log) times on two ranks"; }
done
for f in one/*.csv; do
  cmp -s "$f" "two/${f#one/}" || fail "two ranks wrote another ${f#one/}"
done
echo "two ranks: each branch once, the same files"

sed "s#Directory *= .*#Directory = full#" "$prm" > full.prm
mkdir full; ln -s /dev/full full/parameters.prm
"$exe" full.prm > full.log 2>&1; status=$?
[ $status -eq 4 ] || { cat full.log; fail "exit status $status with a full disk, not 4"; }
grep -q "cannot write full/parameters.prm" full.log || { cat full.log; fail "the file is not named"; }
echo "full disk: $(cat full.log)"
