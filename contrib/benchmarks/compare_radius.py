#!/usr/bin/python3
"""Max |R_eq - R_eq,reduced| / R0 between two mbshell-dynamics time series
(the coupled run at its own steps, the reduced one interpolated linearly at
its much finer steps)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

coupled = results.columns(sys.argv[1])
reduced = results.columns(sys.argv[2])
R0 = reduced['R_eq_um'][0]
R_ref = np.interp(coupled['t'], reduced['t'], reduced['R_eq_um'])
print('%.3e %d %.2f' % (np.abs(coupled['R_eq_um'] - R_ref).max() / R0,
                        len(coupled) - 1, coupled['newton_its'][1:].mean()))
