"""pvbatch test: load the Landslide plugin from the build tree, apply each filter to a failed run of the
reference slope, and check the numbers against the headless analysis (`landslide analyze`) and physics.
Usage: pvbatch plugin_filters.py PLUGIN.so RUN_DIR"""
import json
import math
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (ParaView's scripting interface)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvcheck import check, field, finish, load, output  # noqa: E402

plugin, run = sys.argv[1], sys.argv[2]
load(plugin, globals())

summary = json.load(open(os.path.join(run, "summary.json")))
analysis = json.load(open(os.path.join(run, "analysis", "analysis.json")))
reader = PVDReader(FileName=os.path.join(run, "sph.pvd"))
last = reader.TimestepValues[-1]
view_time = last
reader.UpdatePipeline(last)

slip = LandslideSlipSurface(Input=reader)
slip.UpdatePipeline(last)
check(field(slip, "found") == 1.0, "slip surface found on a failed run")
check(abs(field(slip, "mobilised_volume_m3") - analysis["mobilised_volume_m3"]) < 1e-9,
      "plugin and headless analysis agree on the mobilised volume (%.3f m^3/m)" % field(slip, "mobilised_volume_m3"))
mass = output(slip, 1)
volume = sum(mass.GetPointData().GetArray("mass").GetTuple1(i) / mass.GetPointData().GetArray("density").GetTuple1(i)
             for i in range(mass.GetNumberOfPoints()))
check(mass.GetNumberOfPoints() > 0 and abs(volume - field(slip, "mobilised_volume_m3")) < 1e-6,
      "mobilised mass output: %d particles, %.3f m^3/m" % (mass.GetNumberOfPoints(), volume))
surface = output(slip)
xs = [surface.GetPoint(i)[0] for i in range(surface.GetNumberOfPoints())]
ys = [surface.GetPoint(i)[1] for i in range(surface.GetNumberOfPoints())]
toe_end = max(range(len(xs)), key=lambda i: xs[i])
check(abs(xs[toe_end] - 35.0) < 4.0 and ys[toe_end] < 2.0,
      "slip surface leaves through the toe region (%.2f, %.2f)" % (xs[toe_end], ys[toe_end]))

strain = LandslidePlasticStrainField(Input=reader, SampleDimensions=[101, 25, 1])
strain.UpdatePipeline(last)
image = output(strain)
rate = image.GetPointData().GetArray("plastic_strain_rate")
inside = image.GetPointData().GetArray("inside_material")
n_in = sum(1 for i in range(image.GetNumberOfPoints()) if inside.GetTuple1(i) > 0.5)
n_nan = sum(1 for i in range(image.GetNumberOfPoints()) if math.isnan(rate.GetTuple1(i)))
check(n_in > 0 and n_nan > 0, "plastic strain grid is masked outside the soil (%d inside, %d NaN)" % (n_in, n_nan))

deposit = LandslideDepositGeometry(Input=reader)
deposit.UpdatePipeline(last)
# The profile integral and the particle volumes (mass / density) are two measures of one deposit.
check(abs(field(deposit, "volume_m3") / field(deposit, "particle_volume_m3") - 1.0) < 0.05,
      "deposit profile volume %.1f and particle volume %.1f m^3/m agree within 5%%"
      % (field(deposit, "volume_m3"), field(deposit, "particle_volume_m3")))
check(abs(field(deposit, "max_thickness_m") - 10.0) < 0.5,
      "deposit thickness %.2f m is the crest height" % field(deposit, "max_thickness_m"))

runout = LandslideRunout(Input=reader)
runout.UpdatePipeline(last)
check(abs(field(runout, "runout_distance_m") - analysis["runout_distance_m"]) < 1e-9,
      "run-out %.3f m as in the headless analysis" % field(runout, "runout_distance_m"))
check(field(runout, "runout_distance_m") >= 0.0, "run-out is not negative")

finish()
