# Sourced by the studies' run.sh scripts: the array settling holds the
# Forcing entries (prm_variant.py arguments) of the settling rule of
# studies/defects, used by the searches and the map: every run until its
# last five two-period means agree within 2 %, at least 10 and at most 30
# periods (doc/sweeps.md, "Settling").
settling=("Forcing/Duration in periods=until settled" "Forcing/Settling/Two-period means=5"
  "Forcing/Settling/Tolerance=0.02" "Forcing/Settling/Minimum periods=10"
  "Forcing/Settling/Maximum periods=30")
