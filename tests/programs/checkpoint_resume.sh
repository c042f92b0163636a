#!/bin/bash
# Checkpoints and --resume (doc/checkpoints.md), on the coupled solver with
# the short dimpled prm on a coarse mesh and the direct linear solver (the
# lagged GMRES preconditioner is not part of a checkpoint, so with it a
# resumed run agrees only to the GMRES tolerance):
# 1. half the run, then --resume with the full duration: timeseries.csv,
#    periods.csv and shell.pvd equal those of the uninterrupted run;
# 2. SIGTERM after the first checkpoint: exit 128 + 15, a message, whole rows
#    only; --resume gives the uninterrupted run again;
# 3. --resume refuses other parameters (naming the entry, leaving
#    parameters.prm as it was), a missing
#    checkpoint, and a program without checkpoints; it accepts a checkpoint
#    that lacks an entry (one written by an older build) with that entry at
#    its default; it refuses a checkpoint whose tables are missing or
#    shorter than it records, and a damaged one (a byte flipped); it refuses a number changed beyond its 6th digit;
#    sweep values that agree to 6 digits, or have more than 10, get folders
#    of their own and are skipped when resumed; a second run in the
#    directory of a run under way is refused; a resumed sweep refuses runs
#    made with other parameters and continues finished runs it now needs
#    longer; a Duration below the checkpoint is refused, one at it runs
#    nothing and makes the final outputs again; a new sweep removes only
#    what the earlier one recorded; on two ranks a refusal is printed once;
# 4. mbshell-sweep killed in its second run and started again with --resume
#    skips the first run and continues the second: sweep.csv equals the
#    uninterrupted sweep's (wall times aside);
# 5. the same on two ranks, stopped by SIGTERM to mpirun;
# 6. a write failure on one rank of a two-rank sweep ends the job in
#    seconds with that rank's message.
set -u
. "$(dirname "$0")/coarse_coupled.sh"
dyn=$1; sweep=$2; static=$3; prm=$4; dir=$5
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
coarse() { # directory duration
  cat "$prm"
  coarse_coupled_settings
  printf 'subsection Flow\n  set Linear solver = direct\nend\n'
  printf 'subsection Forcing\n  set Duration in periods = %s\nend\n' "$2"
  printf 'subsection Output\n  set Directory = %s\n  set Interval in periods = 0.25\n  set Checkpoint interval in periods = 0.25\n  set Test mode = true\nend\n' "$1"
}
same_run() { # a b: the tables and the PVD records (not their date line)
  cmp -s "$1/timeseries.csv" "$2/timeseries.csv" || fail "$2/timeseries.csv differs from $1's"
  cmp -s "$1/periods.csv" "$2/periods.csv" || fail "$2/periods.csv differs from $1's"
  [ "$(grep -v generated "$1/shell.pvd")" = "$(grep -v generated "$2/shell.pvd")" ] || fail "$2/shell.pvd differs"
}
# The wait for a file, and the kill of a run before its end.
kill_after() { # file pid
  for i in $(seq 1 600); do [ -f "$1" ] && break; sleep 0.05; done
  [ -f "$1" ] || fail "no $1"
  kill -0 "$2" 2>/dev/null || fail "the run ended before it could be stopped"
  kill -TERM "$2"
}

coarse full 1 > full.prm
coarse part 1 > part.prm
coarse part 0.5 > part-half.prm
coarse killed 1 > killed.prm
"$dyn" full.prm > full.log 2>&1 || { cat full.log; fail "uninterrupted run"; }
[ -f full/checkpoint.bin ] || fail "no checkpoint at the end"

# 1. Half, then resumed to the end.
"$dyn" part-half.prm > half.log 2>&1 || { cat half.log; fail "half run"; }
"$dyn" --resume part.prm > resume.log 2>&1 || { cat resume.log; fail "resumed run"; }
grep -q "resuming from part/checkpoint.bin at t = 3.14159" resume.log || { cat resume.log; fail "no resume message"; }
same_run full part
echo "resumed at half time: same files"

# 2. SIGTERM after the first checkpoint.
"$dyn" killed.prm > killed.log 2>&1 &
pid=$!
kill_after killed/checkpoint.bin $pid
wait $pid
status=$?
[ $status -eq 143 ] || { cat killed.log; fail "exit status $status after SIGTERM, not 143"; }
grep -q "stopped by signal 15 .* continue with --resume" killed.log || { cat killed.log; fail "no stop message"; }
awk -F, 'NF != 19 { print "row " NR " has " NF " fields"; exit 1 }' killed/timeseries.csv || fail "a partial row"
rows=$(($(wc -l < killed/timeseries.csv) - 1))
[ $rows -lt 45 ] || fail "the run was not stopped early ($rows rows)"
"$dyn" --resume killed.prm > killed-resume.log 2>&1 || { cat killed-resume.log; fail "resume after SIGTERM"; }
same_run full killed
echo "stopped after $rows of 45 rows, resumed: same files"

# 3. Refusals.
sed 's/chi (N\/m) *= 2/chi (N\/m) = 1/' part.prm > other.prm
grep -q "chi (N/m) = 1" other.prm || fail "test setup: chi not replaced"
"$dyn" --resume other.prm > other.log 2>&1 && fail "resumed with another chi"
grep -q "other parameters .*Area dilatation modulus chi" other.log || { cat other.log; fail "the changed entry is not named"; }
grep -q "chi (N/m) *= *2 *$" part/parameters.prm || fail "a refused resume rewrote parameters.prm"
sed 's/Reference frequency (MHz) *= *\([0-9.]*\)/Reference frequency (MHz) = \10000001/' part.prm > digits.prm
grep -q "Reference frequency (MHz) = [0-9.]*0000001" digits.prm || fail "test setup: the frequency not changed"
"$dyn" --resume digits.prm > digits.log 2>&1 && fail "resumed with the frequency changed beyond its 6th digit"
grep -q "other parameters .*Reference frequency" digits.log || { cat digits.log; fail "the frequency changed beyond its 6th digit is not named"; }
coarse nothing 1 > nothing.prm
"$dyn" --resume nothing.prm > nothing.log 2>&1 && fail "resumed without a checkpoint"
grep -q "no checkpoint nothing/checkpoint.bin" nothing.log || { cat nothing.log; fail "no message for a missing checkpoint"; }
"$static" --resume part.prm > static.log 2>&1
[ $? -eq 2 ] || fail "mbshell-static accepted --resume"
echo "refusals: other parameters (also beyond the 6th digit), no checkpoint, mbshell-static"

# 3a. A table the checkpoint appends to, missing or cut short: refused,
# naming the file, and the table is not padded.
for t in timeseries periods; do
  cp -r full lost-$t
  coarse lost-$t 1.25 > lost-$t.prm
done
rm lost-timeseries/timeseries.csv
head -c 20 full/periods.csv > lost-periods/periods.csv
for t in timeseries periods; do
  "$dyn" --resume lost-$t.prm > lost-$t.log 2>&1 && fail "resumed with $t.csv lost"
  grep -q "cannot resume: lost-$t/$t.csv" lost-$t.log || { cat lost-$t.log; fail "the lost $t.csv is not named"; }
done
[ ! -e lost-timeseries/timeseries.csv ] || fail "a missing timeseries.csv was created"
[ "$(wc -c < lost-periods/periods.csv)" -eq 20 ] || fail "a short periods.csv was padded"
echo "refusals: a missing and a short table"

# 3a'. A damaged checkpoint (one byte flipped, in the parameters, the
# state or the outputs' part): refused as damaged, nothing resumed.
size=$(wc -c < full/checkpoint.bin)
for offset in 100 3000 10000 $((size / 2)) $((size - 10)); do
  rm -rf damaged; cp -r full damaged
  /usr/bin/python3 -c "import sys; f = open(sys.argv[1], 'r+b'); f.seek(int(sys.argv[2])); b = f.read(1); f.seek(int(sys.argv[2])); f.write(bytes([b[0] ^ 0x10]))" damaged/checkpoint.bin $offset
  coarse damaged 1.25 > damaged.prm
  "$dyn" --resume damaged.prm > damaged.log 2>&1 && fail "resumed from a checkpoint with byte $offset flipped"
  grep -q "checkpoint damaged/checkpoint.bin is damaged" damaged.log || { cat damaged.log; fail "byte $offset flipped: not reported as damage"; }
done
echo "refusals: a checkpoint with one byte flipped (5 places of $size bytes)"

# 3b. A checkpoint of a build that did not have an entry yet (the entry
# removed from the checkpoint's parameter text) resumes with that entry at
# its default, and is refused with it at another value.
here=$(cd "$(dirname "$0")" && pwd)
coarse older 0.5 > older-half.prm
coarse older 1 > older.prm
"$dyn" older-half.prm > older-half.log 2>&1 || { cat older-half.log; fail "half run"; }
cp older/checkpoint.bin older-checkpoint.bin
"$here/drop_checkpoint_entry.py" older/checkpoint.bin "Mesh stiffening" || fail "test setup: entry not removed"
"$dyn" --resume older.prm > older.log 2>&1 || { cat older.log; fail "a checkpoint without the entry did not resume"; }
same_run full older
cp older-checkpoint.bin older/checkpoint.bin
"$here/drop_checkpoint_entry.py" older/checkpoint.bin "Mesh stiffening"
printf 'subsection Flow\n  set Mesh stiffening = 2\nend\n' | cat older.prm - > older-other.prm
"$dyn" --resume older-other.prm > older-other.log 2>&1 && fail "resumed with a new entry off its default"
grep -q "Mesh stiffening = 2' now; the checkpoint's build had no such entry" older-other.log || { cat older-other.log; fail "the new entry is not named"; }
echo "a checkpoint of an older build: resumed at the new entry's default (same files), refused off it"

# 3d. One directory, one run: a second run in the directory of a run under
# way is refused, naming the holder; after the first has ended, its lock
# file is no obstacle.
coarse busy 1 > busy.prm
coarse busy 0.25 > busy-short.prm
"$dyn" busy.prm > busy.log 2>&1 &
pid=$!
for i in $(seq 1 600); do [ -f busy/timeseries.csv ] && break; sleep 0.05; done
"$dyn" busy-short.prm > busy-second.log 2>&1 && fail "a second run wrote into the directory of a run under way"
grep -q "busy is in use by another run (mbshell-dynamics, PID $pid on host" busy-second.log || { cat busy-second.log; fail "the holder is not named"; }
wait $pid || { cat busy.log; fail "the first run failed beside the refused one"; }
"$dyn" busy-short.prm > busy-after.log 2>&1 || { cat busy-after.log; fail "the directory stayed locked after its run ended"; }
echo "one directory, one run: the second refused while the first ran, accepted after"

# Sweeps of the reduced model (the sphere demo).
sphere_sweep() { # directory periods chi frequencies
  sed -e "s/Duration in periods = 3/Duration in periods = $2/" \
      -e "s/Directory *= .*/Directory = $1/" \
      -e "s/chi (N\/m) *= *2/chi (N\/m) = $3/" \
      "$(dirname "$prm")/dynamics-sphere-demo.prm"
  printf 'subsection Sweep\n  set Frequencies (MHz) = %s\nend\n' "$4"
}

# 3c. Sweep values beyond 6 and 10 digits (one period): distinct folders,
# and a resume skips every finished run.
sphere_sweep digits-sweep 1 2 "0.1, 0.30000000000000004, 0.5, 0.5000001" > digits-sweep.prm
"$sweep" digits-sweep.prm > digits-sweep.log 2>&1 || { cat digits-sweep.log; fail "the sweep of many digits"; }
[ "$(ls -d digits-sweep/f*MHz-eps* | wc -l)" -eq 4 ] || { ls digits-sweep; fail "the sweep's runs share folders"; }
[ "$(tail -n +2 digits-sweep/sweep.csv | wc -l)" -eq 4 ] || fail "not four rows"
"$sweep" --resume digits-sweep.prm > digits-resume.log 2>&1 || { cat digits-resume.log; fail "the resume of the sweep of many digits"; }
[ "$(grep -c "(finished before, skipped)" digits-resume.log)" -eq 4 ] || { cat digits-resume.log; fail "not every finished run skipped"; }
echo "a sweep of values beyond 6 and 10 digits: four folders, all skipped on resume"

# 3e. A resumed sweep and the parameters of its finished runs: another chi
# is refused (naming the run and the entry, parameters.prm kept); a longer
# Duration continues the finished runs, which then equal those of a sweep
# run that long from the start.
sphere_sweep longer 1 2 "0.5, 1.5" > longer-1.prm
sphere_sweep longer 2 2 "0.5, 1.5" > longer-2.prm
sphere_sweep longer 1 0.5 "0.5, 1.5" > longer-chi.prm
sphere_sweep straight 2 2 "0.5, 1.5" > straight.prm
"$sweep" longer-1.prm > longer-1.log 2>&1 || { cat longer-1.log; fail "the one-period sweep"; }
"$sweep" --resume longer-chi.prm > longer-chi.log 2>&1 && fail "a sweep resumed with another chi"
grep -q "the run f[0-9.]*MHz-eps0.1 cannot continue in this sweep: .*Area dilatation modulus chi" longer-chi.log || { cat longer-chi.log; fail "the changed chi is not named"; }
grep -q "chi (N/m) *= *2 *$" longer/parameters.prm || fail "a refused sweep resume rewrote parameters.prm"
"$sweep" --resume longer-2.prm > longer-2.log 2>&1 || { cat longer-2.log; fail "the sweep made longer"; }
[ "$(grep -c "skipped" longer-2.log)" -eq 0 ] || { cat longer-2.log; fail "a finished run was skipped though the sweep is longer"; }
"$sweep" straight.prm > straight.log 2>&1 || { cat straight.log; fail "the two-period sweep"; }
[ "$(cut -d, -f1-18 longer/sweep.csv)" = "$(cut -d, -f1-18 straight/sweep.csv)" ] || { cat longer/sweep.csv straight/sweep.csv; fail "the lengthened sweep differs from the two-period one"; }
echo "a resumed sweep: another chi refused, a longer Duration continues the finished runs (same rows)"

# 3f. A resume's Duration against the checkpoint (the sphere demo's step
# response, three periods): below it refused, naming the entry,
# parameters.prm kept; at it "nothing left to run", and the final outputs
# (resonance.csv, spectrum.csv, written at the end) made again: a run
# killed between its last checkpoint and its end is completed.
sphere_run() { # directory periods
  sed -e "s/Duration in periods = 3/Duration in periods = $2/" \
      -e "s/Directory *= .*/Directory = $1/" -e "s/\(set Type *=\).*/\1 step/" \
      "$(dirname "$prm")/dynamics-sphere-demo.prm"
  printf 'subsection Resonance\n  set Analyse step response = true\nend\n'
}
sphere_run sphere 3 > sphere-3.prm
sphere_run sphere 2 > sphere-2.prm
"$dyn" sphere-3.prm > sphere-3.log 2>&1 || { cat sphere-3.log; fail "the sphere demo"; }
cp -r sphere sphere-before
"$dyn" --resume sphere-2.prm > sphere-2.log 2>&1 && fail "a resume with a shorter Duration"
grep -q "'Forcing/Duration in periods' = '2' is not allowed: at least the 3 periods the checkpoint sphere/checkpoint.bin has reached" sphere-2.log || { cat sphere-2.log; fail "the shorter Duration is not named"; }
grep -q "Duration in periods *= 3$" sphere/parameters.prm || fail "a refused resume rewrote parameters.prm"
rm sphere/resonance.csv sphere/spectrum.csv
"$dyn" --resume sphere-3.prm > sphere-again.log 2>&1 || { cat sphere-again.log; fail "a resume at the end"; }
grep -q "nothing left to run" sphere-again.log || { cat sphere-again.log; fail "no note that nothing was left to run"; }
for f in $(cd sphere-before && ls); do
  [ "$(grep -av generated sphere-before/$f | md5sum)" = "$(grep -av generated sphere/$f | md5sum)" ] || fail "sphere/$f changed by a resume at the end"
done
echo "a resume's Duration: below the checkpoint refused, at it nothing run and the final outputs made again"
# A resume in a directory whose outputs have no record (a build that kept
# none): it adopts them, so a later new run removes them all, the ones
# before the resume included.
sphere_run adopt 2 > adopt-2.prm
sphere_run adopt 3 > adopt-3.prm
sphere_run adopt 1 > adopt-1.prm
"$dyn" adopt-2.prm > adopt-2.log 2>&1 || { cat adopt-2.log; fail "the two-period sphere"; }
rm adopt/.mbshell-outputs
"$dyn" --resume adopt-3.prm > adopt-3.log 2>&1 || { cat adopt-3.log; fail "the resume without a record"; }
grep -qx "shell-00000.vtu" adopt/.mbshell-outputs || fail "the outputs before the resume were not adopted"
last=$(ls adopt/shell-*.vtu | tail -1)
"$dyn" adopt-1.prm > adopt-1.log 2>&1 || { cat adopt-1.log; fail "the new one-period run"; }
[ -e "$last" ] && fail "an adopted output ($last) outlived a new run"
echo "a resume without a record adopts the outputs it continues"

# 3g. A new sweep in the directory of an earlier one removes only what that
# one recorded: a renamed run folder stays, and so does a run folder with a
# file of the user's in it (with that file alone).
sphere_sweep again 1 2 "0.5, 1.5" > again.prm
"$sweep" again.prm > again-1.log 2>&1 || { cat again-1.log; fail "the first sweep"; }
mv again/f0.5MHz-eps0.1 again/f0.5MHz-eps0.1-keep
echo mine > again/f1.5MHz-eps0.1/notes.txt
sed -i 's/Frequencies (MHz) = 0.5, 1.5/Frequencies (MHz) = 1/' again.prm
"$sweep" again.prm > again-2.log 2>&1 || { cat again-2.log; fail "the second sweep"; }
[ -f again/f0.5MHz-eps0.1-keep/timeseries.csv ] || fail "a renamed run folder was deleted"
[ "$(ls again/f1.5MHz-eps0.1)" = notes.txt ] || fail "the run folder with the user's file: $(ls again/f1.5MHz-eps0.1 | tr '\n' ' ')"
[ "$(ls -d again/f*MHz* | tr '\n' ' ')" = "again/f0.5MHz-eps0.1-keep again/f1.5MHz-eps0.1 again/f1MHz-eps0.1 " ] || fail "the sweep's folders: $(ls again | tr '\n' ' ')"
echo "a new sweep over an old one: a renamed folder and a user's file kept, the old runs' outputs removed"

# 3h. On two ranks a message every rank has is printed once (the reduced
# model runs on rank 0 alone: its checkpoint of one rank resumes on two).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mpirun -np 2 "$dyn" --resume sphere-2.prm > twice.log 2>&1 && fail "two ranks: a resume with a shorter Duration"
[ "$(grep -c "is not allowed: at least the 3 periods" twice.log)" -eq 1 ] || { cat twice.log; fail "two ranks: the refusal printed $(grep -c "is not allowed" twice.log) times"; }
echo "two ranks: a refusal printed once"

# 4. A sweep killed in its second run.
# Three periods a run: a SIGTERM sent when a run has its first checkpoint
# (0.25 periods) must reach the ranks before the run ends, also on a loaded
# machine (one period, about 2 s, was not always enough).
sweep_prm() { # directory
  coarse "$1" 3 | grep -v "Checkpoint interval"
  printf 'subsection Output\n  set Checkpoint interval in periods = 0.25\nend\n'
  printf 'subsection Sweep\n  set Frequencies (MHz) = 0.5, 0.6\n  set Case label = I\nend\n'
}
sweep_prm sweep-full > sweep-full.prm
sweep_prm sweep-killed > sweep-killed.prm
"$sweep" sweep-full.prm > sweep-full.log 2>&1 || { cat sweep-full.log; fail "uninterrupted sweep"; }
"$sweep" sweep-killed.prm > sweep-killed.log 2>&1 &
pid=$!
# The runs go in order of cost: 0.6 MHz first (the same steps per period).
first=$(grep -o 'f[0-9.]*MHz-eps[0-9.]*: ok' sweep-full.log | head -1 | cut -d: -f1)
second=$(grep -o 'f[0-9.]*MHz-eps[0-9.]*: ok' sweep-full.log | tail -1 | cut -d: -f1)
for i in $(seq 1 600); do [ -f sweep-killed/$first/run.csv ] && break; sleep 0.05; done
kill_after sweep-killed/$second/checkpoint.bin $pid
wait $pid
status=$?
[ $status -eq 143 ] || { cat sweep-killed.log; fail "sweep exit status $status after SIGTERM"; }
[ -f sweep-killed/sweep.csv ] && fail "a stopped sweep wrote sweep.csv"
"$sweep" --resume sweep-killed.prm > sweep-resume.log 2>&1 || { cat sweep-resume.log; fail "resumed sweep"; }
grep -q "$first: ok (finished before, skipped)" sweep-resume.log || { cat sweep-resume.log; fail "the finished run was not skipped"; }
grep -q "resuming from sweep-killed/$second/checkpoint.bin" sweep-resume.log || { cat sweep-resume.log; fail "the stopped run was not resumed"; }
[ "$(cut -d, -f1-18 sweep-full/sweep.csv)" = "$(cut -d, -f1-18 sweep-killed/sweep.csv)" ] || fail "the resumed sweep's rows differ"
same_run sweep-full/$second sweep-killed/$second
echo "sweep stopped in $second, resumed: $first skipped, same sweep.csv"

# 5. The same sweep on two ranks (a run per rank), stopped by SIGTERM to
# mpirun once both runs have a checkpoint, resumed on two ranks: the rows
# and the runs equal the uninterrupted one-rank sweep's.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
sweep_prm sweep-two > sweep-two.prm
mpirun -np 2 "$sweep" sweep-two.prm > sweep-two.log 2>&1 &
pid=$!
for run in $first $second; do
  for i in $(seq 1 600); do [ -f sweep-two/$run/checkpoint.bin ] && break; sleep 0.05; done
done
kill_after sweep-two/$first/checkpoint.bin $pid
wait $pid
status=$?
[ $status -ne 0 ] || { cat sweep-two.log; fail "two-rank sweep: exit status 0 after SIGTERM"; }
[ -f sweep-two/sweep.csv ] && fail "a stopped two-rank sweep wrote sweep.csv"
grep -q "checkpoint" sweep-two.log || { cat sweep-two.log; fail "two-rank sweep: no note on the checkpoint"; }
mpirun -np 2 "$sweep" --resume sweep-two.prm > sweep-two-resume.log 2>&1 || { cat sweep-two-resume.log; fail "resumed two-rank sweep"; }
grep -q "resuming from" sweep-two-resume.log || { cat sweep-two-resume.log; fail "two-rank sweep: nothing resumed"; }
[ "$(cut -d, -f1-18 sweep-full/sweep.csv)" = "$(cut -d, -f1-18 sweep-two/sweep.csv)" ] || fail "the resumed two-rank sweep's rows differ"
same_run sweep-full/$first sweep-two/$first
same_run sweep-full/$second sweep-two/$second
echo "two-rank sweep stopped (status $status), resumed: same sweep.csv and runs"

# 6. A write failure on one rank of a two-rank sweep (a directory where the
# first run's checkpoint goes, in a sweep resumed before it ran): the whole
# job ends within seconds, non-zero, with that rank's message naming the
# file, while the other rank is still in its run.
sweep_prm sweep-fail > sweep-fail.prm
mkdir -p "sweep-fail/$first/checkpoint.bin.tmp"
start=$(date +%s)
timeout 60 mpirun -np 2 "$sweep" --resume sweep-fail.prm > sweep-fail.log 2>&1
status=$?
took=$(($(date +%s) - start))
[ $status -ne 124 ] || { cat sweep-fail.log; fail "the two-rank sweep with a failing rank hangs"; }
[ $status -ne 0 ] || { cat sweep-fail.log; fail "exit status 0 after a write failure"; }
grep -q "\[rank [01]\] $first: write error: .*checkpoint.bin.tmp" sweep-fail.log || { cat sweep-fail.log; fail "the failing rank's message is missing"; }
[ $took -lt 30 ] || fail "the failed sweep took $took s to end"
[ -f sweep-fail/sweep.csv ] && fail "a failed two-rank sweep wrote sweep.csv"
echo "a write failure on one of two ranks: the job ended in $took s (status $status) with its message"
