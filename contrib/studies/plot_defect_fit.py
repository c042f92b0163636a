#!/usr/bin/python3
"""The north-dimple branch of the defect fitted to static points, beside the
literal defect's branch, with the points and their uncertainty.

Usage: plot_defect_fit.py FIT_DIR LITERAL_BRANCH.csv out.png
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import mbshell_results as results

plt = results.pyplot()


def main():
    fit_dir, literal, png = sys.argv[1:4]
    fit = results.rows(os.path.join(fit_dir, "defect-fit.csv"))[0]
    points = results.columns(os.path.join(fit_dir, "defect-fit-points.csv"))
    fitted = results.columns(os.path.join(fit_dir, "branch-dimple-north.csv"))
    lit = results.columns(literal)
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.plot(lit["eps"], lit["V_over_V0"], "C0-", lw=1.2,
            label="literal defect: w0 = 0.1, R0/R_sph = 0.999")
    ax.plot(fitted["eps"], fitted["V_over_V0"], "C3-", lw=1.2,
            label="fitted: theta0 = %.3f +- %.3f, w0 = %.3f +- %.3f"
            % (float(fit["theta0"]), float(fit["sigma_theta0"]),
               float(fit["w0"]), float(fit["sigma_w0"])))
    ax.errorbar(points["eps"], points["V_over_V0"], yerr=float(fit["uncertainty"]),
                fmt="ks", ms=5, label="static points fitted")
    ax.plot(points["eps"], points["V_over_V0_fit"], "C3o", mfc="none", ms=8,
            label="fitted branch at the points")
    ax.set_xlabel("eps")
    ax.set_ylabel("V/V0")
    ax.set_xlim(0, 1.5)
    ax.set_title("Case I north dimple fitted: rms residual %.4f, chi2/dof %.2g"
                 % (float(fit["rms_residual"]), float(fit["chi2_per_dof"])))
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    results.finish(fig, png)


if __name__ == "__main__":
    main()
