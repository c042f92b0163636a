#!/bin/bash
# Output/Flow format = hdf5 on a half-period coupled run of the short
# dimpled prm on the coarse mesh: one flow_NNNNN.h5 per output and
# flow.xdmf, read back by ParaView (contrib/flow_ranges.py under pvbatch)
# with the same times and the same field ranges as the VTU output of the
# same run; a run resumed from its checkpoint at a quarter period writes
# the same flow.xdmf as the uninterrupted one.
set -u
. "$(dirname "$0")/coarse_coupled.sh"
exe=$1; prm=$2; script=$3; dir=$4
rm -rf "$dir"; mkdir -p "$dir"; cd "$dir"
fail() { echo "FAILED: $*"; exit 1; }
command -v pvbatch > /dev/null || fail "no pvbatch (contrib/setup.sh installs paraview)"
make_prm() { # directory format periods
  { cat "$prm"
    coarse_coupled_settings
    printf 'subsection Forcing\n  set Duration in periods = %s\nend\n' "$3"
    printf 'subsection Output\n  set Directory = %s\n  set Flow format = %s\n  set Interval in periods = 0.05\n  set Checkpoint interval in periods = 0.25\n  set Test mode = true\nend\n' "$1" "$2"
  } > "$1.prm"
}
make_prm h5 hdf5 0.5
make_prm vtu vtu 0.5
make_prm resumed hdf5 0.25
for r in h5 vtu resumed; do
  "$exe" $r.prm > $r.log 2>&1 || { cat $r.log; fail "the $r run"; }
done
make_prm resumed hdf5 0.5
"$exe" --resume resumed.prm > resumed-2.log 2>&1 || { cat resumed-2.log; fail "the resume"; }
[ "$(ls h5/flow_*.h5 | wc -l)" -eq 11 ] || fail "h5 files: $(ls h5)"
ls h5 | grep -q "^flow_.*vtu$\|^flow.pvd$" && fail "VTU flow files written with Flow format = hdf5"
cmp h5/flow.xdmf resumed/flow.xdmf || fail "the resumed run's flow.xdmf differs"
pvbatch "$script" h5/flow.xdmf > h5.csv 2> h5.err || { cat h5.err; fail "pvbatch on flow.xdmf"; }
pvbatch "$script" vtu/flow.pvd > vtu.csv 2> vtu.err || { cat vtu.err; fail "pvbatch on flow.pvd"; }
[ "$(grep -c '^[0-9]' h5.csv)" -eq 11 ] || { cat h5.csv; fail "times in flow.xdmf"; }
# The same times and ranges (the point counts differ: the HDF5 file
# shares vertices between cells).
cut -d, -f1,3- h5.csv > a.csv; cut -d, -f1,3- vtu.csv > b.csv
numdiff -q -s ' \t\n,' -r 1e-12 -a 1e-14 a.csv b.csv > /dev/null ||
  { paste -d'|' a.csv b.csv; fail "HDF5 and VTU fields differ"; }
echo ALL OK
