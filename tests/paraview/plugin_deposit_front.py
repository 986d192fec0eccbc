"""pvbatch test: the Landslide Deposit Front filter in ParaView on a finished DEM column collapse gives the
run's own summary.json run-out (the solver's rule, read from the snapshot's field data), and a thicker
front ends no further out.
Usage: pvbatch plugin_deposit_front.py PLUGIN.so RUN_DIR"""
import json
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (ParaView's scripting interface)

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pvcheck import check, field, finish, load  # noqa: E402

plugin, run = sys.argv[1], sys.argv[2]
load(plugin, globals())

summary = json.load(open(os.path.join(run, "summary.json")))
L0 = summary["runout"]["initial_length_m"]
reader = PVDReader(FileName=os.path.join(run, "dem.pvd"))
last = reader.TimestepValues[-1]
front = LandslideDepositFront(Input=reader, InitialLength=L0)
front.UpdatePipeline(last)
n = field(front, "normalised_runout")
check(abs(n - summary["runout"]["normalised"]) < 1e-9,
      "(L - L0)/L0 = %.4f as in summary.json (%.4f)" % (n, summary["runout"]["normalised"]))
check(abs(field(front, "final_height_m") - summary["deposit"]["final_height_m"]) < 1e-9,
      "final height %.4f m as in summary.json" % field(front, "final_height_m"))
check(field(front, "detached_particles") == summary["deposit"]["detached_particles"],
      "%d detached grains as in summary.json" % field(front, "detached_particles"))
thick = LandslideDepositFront(Input=reader, InitialLength=L0, MinThickness=0.005)
thick.UpdatePipeline(last)
check(abs(field(thick, "front_thickness_m") - 0.005) < 1e-12 and field(thick, "front_x_m") <= field(front, "front_x_m"),
      "a front at least 5 mm thick ends at %.4f m, no further than the d/4 front at %.4f m"
      % (field(thick, "front_x_m"), field(front, "front_x_m")))
finish()
