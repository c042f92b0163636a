# pvbatch script (ParaView 5.11): the liquid around the shell of a dynamic
# run at its maximum compression and its maximum expansion, as PNGs:
# the pressure disturbance in colour and the velocity as arrows, on the
# meridian plane mirrored about the axis.
#
#   xvfb-run -a pvbatch contrib/render_flow.py RUN-DIR [PERIOD]
#
# The instants are those of extremes.csv (the last completed period, or
# PERIOD), each taken as the nearest output of flow.pvd; a run without
# extremes.csv (a step response) is drawn at the outputs of least and
# largest volume in timeseries.csv. Writes RUN-DIR/flow-compression.png
# and RUN-DIR/flow-expansion.png.
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mbshell_results as results

from paraview.simple import (Calculator, ColorBy, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetScalarBar, Glyph,
                             PVDReader, Reflect, Render, SaveScreenshot, Show,
                             Text)

run = sys.argv[1]
wanted_period = int(sys.argv[2]) if len(sys.argv) > 2 else None


def instants():
    """(label, t_us) of the maximum compression and expansion."""
    extremes = os.path.join(run, "extremes.csv")
    if os.path.exists(extremes):
        rows = [r for r in results.rows(extremes)
                if r["source"] == "dynamic"]
        if rows:
            period = wanted_period or max(int(r["period"]) for r in rows)
            chosen = {r["kind"]: float(r["t_us"]) for r in rows
                      if int(r["period"]) == period}
            if len(chosen) == 2:
                return [("compression", chosen["compression"]),
                        ("expansion", chosen["expansion"])], period
            sys.exit("extremes.csv has no period %d" % period)
    series = results.rows(os.path.join(run, "timeseries.csv"))
    least = min(series, key=lambda r: float(r["V_over_V0"]))
    largest = max(series, key=lambda r: float(r["V_over_V0"]))
    return [("compression", float(least["t_us"])),
            ("expansion", float(largest["t_us"]))], None


def centroid(t_us):
    """z_cm / R0 of the time-series row nearest t_us (0 without the data)."""
    try:
        # A sweep's run has the parameters one folder up.
        prm = [os.path.join(d, "parameters.prm") for d in (run, os.path.join(run, ".."))]
        text = open(next(f for f in prm if os.path.exists(f))).read()
        R0 = float(re.search(r"set Equivalent radius R0 \(um\)\s*=\s*([0-9.eE+-]+)", text).group(1))
        rows = results.rows(os.path.join(run, "timeseries.csv"))
        row = min(rows, key=lambda r: abs(float(r["t_us"]) - t_us))
        return float(row["z_cm_um"]) / R0
    except (OSError, AttributeError, ValueError, StopIteration):
        return 0.


reader = PVDReader(FileName=os.path.join(run, "flow.pvd"))
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
if not times:
    sys.exit("flow.pvd of %s has no outputs" % run)
whole = Reflect(Input=reader, Plane="X Min", CopyInput=1)
speed = Calculator(Input=whole, ResultArrayName="speed",
                   Function="mag(velocity)")
arrows = Glyph(Input=whole, GlyphType="Arrow", OrientationArray=["POINTS", "velocity"],
               ScaleArray=["POINTS", "velocity"], GlyphMode="Every Nth Point",
               Stride=3)
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 900]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:  # ParaView 5.11 keeps a palette background unless told otherwise
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
field = Show(whole, view)
ColorBy(field, ("POINTS", "pressure_disturbance"))
lut = GetColorTransferFunction("pressure_disturbance")
lut.ApplyPreset("Cool to Warm", True)
bar = GetScalarBar(lut, view)
bar.Title = "p - P_inf(t) (dimensionless)"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
field.SetScalarBarVisibility(view, True)
glyphs = Show(arrows, view)
glyphs.DiffuseColor = glyphs.AmbientColor = [0.1, 0.1, 0.1]
ColorBy(glyphs, None)
caption = Text()
caption_display = Show(caption, view)
caption_display.Color = [0, 0, 0]
caption_display.FontSize = 14
caption_display.WindowLocation = "Upper Left Corner"

labels, period = instants()
for kind, t_us in labels:
    t = min(times, key=lambda x: abs(x - t_us))
    view.ViewTime = t
    whole.UpdatePipeline(t)
    # The colour range of this instant, symmetric about 0.
    low, high = whole.PointData["pressure_disturbance"].GetRange()
    bound = max(abs(low), abs(high), 1e-12)
    lut.RescaleTransferFunction(-bound, bound)
    vmax = whole.PointData["velocity"].GetRange(-1)[1]
    arrows.ScaleFactor = 0.5 / max(vmax, 1e-12)  # the fastest arrow R0/2
    caption.Text = "%s%s: t = %.3f us (output nearest %.3f us), max |u| = %.3g (dimensionless)" % (
        kind, "" if period is None else " of period %d" % period, t, t_us, vmax)
    Render(view)  # the first render resets the camera; set it after
    zc = centroid(t)  # the mesh translates with the bubble: follow it
    view.CameraPosition = [0, zc, 12]
    view.CameraFocalPoint = [0, zc, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = 2.2  # about 2 R0 around the shell
    Render(view)
    png = os.path.join(run, "flow-%s.png" % kind)
    SaveScreenshot(png, view, ImageResolution=[1000, 900])
    print("wrote", png)
