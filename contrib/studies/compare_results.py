#!/usr/bin/python3
"""Every run of a study's results/ against the same run at an earlier
commit (the committed periods.csv of both). Usage:

    compare_results.py REV studies/NAME

Printed per run: the largest difference of the per-period mean speeds,
relative to the largest period speed of the run at REV and to the largest
of all its runs (a relative error per period means nothing where the mean
speed passes through zero), the largest difference of V_min per period,
and the periods of each.
"""
import io
import os
import subprocess
import sys
import tarfile
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
rev, study = sys.argv[1], sys.argv[2].rstrip("/")
new_dir = os.path.join(root, study, "results")
archive = subprocess.run(["git", "-C", root, "archive", rev, f"{study}/results"],
                         check=True, capture_output=True).stdout
with tempfile.TemporaryDirectory() as tmp:
    tarfile.open(fileobj=io.BytesIO(archive)).extractall(tmp)
    old_dir = os.path.join(tmp, study, "results")
    names = sorted(d for d in os.listdir(new_dir)
                   if os.path.isfile(os.path.join(new_dir, d, "periods.csv")))
    pairs = {}
    for name in names:
        if not os.path.isfile(os.path.join(old_dir, name, "periods.csv")):
            print(f"{name}: not at {rev}")
            continue
        pairs[name] = (results.periods(os.path.join(old_dir, name)),
                       results.periods(os.path.join(new_dir, name)))
    peak = max(abs(old["u_mean_m_per_s"]).max() for old, _ in pairs.values())
    print("run,periods_before,periods_now,du_of_own_peak,du_of_study_peak,"
          "dV_min,own_peak_m_per_s")
    for name, (old, new) in pairs.items():
        n = min(len(old), len(new))
        du = abs(old["u_mean_m_per_s"][:n] - new["u_mean_m_per_s"][:n]).max()
        dv = abs(old["V_min"][:n] - new["V_min"][:n]).max()
        own = abs(old["u_mean_m_per_s"]).max()
        print(f"{name},{len(old)},{len(new)},{du / own:.2e},{du / peak:.2e},"
              f"{dv:.1e},{own:.4g}")
