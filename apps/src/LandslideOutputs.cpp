#include "LandslideOutputs.hpp"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <iostream>
#include <sstream>

#include "AtomicFile.hpp"
#include "PlotScript.hpp"
#include "VtuWriter.hpp"
#include "landslide/coupling/GrainFill.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {
void writePolyData(vtkPolyData* data, const fs::path& path) {
  fs::create_directories(path.parent_path());
  vtkNew<vtkXMLPolyDataWriter> w;
  writeXmlFile(w, data, path);
}
}  // namespace

void writeWallsVtp(const coupling::RunoutGround& ground, double slice, const fs::path& path) {
  const dem::TriangleMesh mesh = coupling::extrudeRing(ground.profile, false, 0.0, slice);
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.triangles()) {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = k == 0 ? t.v0 : (k == 1 ? t.v1 : t.v2);
      ids[k] = pts->InsertNextPoint(v.x(), v.y(), v.z());
    }
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetPolys(cells);
  writePolyData(pd, path);
}

void writeRegionVtp(const coupling::Polygon2& region, const coupling::SlipSurface& slip, double slice,
                    const fs::path& path) {
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  std::vector<vtkIdType> ring;
  for (const auto& v : region.vertices()) ring.push_back(pts->InsertNextPoint(v.x, v.y, 0.5 * slice));
  ring.push_back(ring.front());
  lines->InsertNextCell(static_cast<vtkIdType>(ring.size()), ring.data());
  std::vector<vtkIdType> line;
  for (const auto& v : slip.points) line.push_back(pts->InsertNextPoint(v.x, v.y, 0.5 * slice));
  lines->InsertNextCell(static_cast<vtkIdType>(line.size()), line.data());
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  pd->SetLines(lines);
  writePolyData(pd, path);
}

namespace {
constexpr const char* kFigureScript = R"PY(#!/usr/bin/python3
"""The paper's Figure 6 for a landslide run: grains just after the transition, about 4 s later and at
rest, coloured by speed, with the slip surface and the original slope line. Written by landslide; run
again with: /usr/bin/python3 plot_landslide.py DIR"""
import csv, os, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

root = sys.argv[1]
panels = {}
with open(os.path.join(root, "analysis", "figure6.csv")) as f:
    for row in csv.DictReader(f):
        p = panels.setdefault(int(row["panel"]), {"t": float(row["time_s"]), "x": [], "y": [], "s": [], "v": []})
        p["x"].append(float(row["x_m"])); p["y"].append(float(row["y_m"]))
        p["s"].append(float(row["size_m"])); p["v"].append(float(row["speed_m_s"]))
lines = {}
with open(os.path.join(root, "analysis", "figure6_lines.csv")) as f:
    for row in csv.DictReader(f):
        lines.setdefault(row["line"], ([], []))
        lines[row["line"]][0].append(float(row["x_m"])); lines[row["line"]][1].append(float(row["y_m"]))
vmax = max(max(p["v"]) for p in panels.values()) or 1.0
fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 * len(panels)), sharex=True)
labels = "abc"
for k, ax in zip(sorted(panels), axes):
    p = panels[k]
    sc = ax.scatter(p["x"], p["y"], c=p["v"], s=[4 + 40 * s for s in p["s"]], cmap="viridis", vmin=0, vmax=vmax,
                    linewidths=0)
    gx, gy = lines["original_slope"]; ax.plot(gx, gy, "k--", lw=0.8, label="original slope")
    sx, sy = lines["slip_surface"]; ax.plot(sx, sy, "r-", lw=1.2, label="slip surface")
    fx, fy = lines["runout_ground"]; ax.plot(fx, fy, "k-", lw=0.8)
    ax.set_aspect("equal"); ax.set_ylabel("y (m)")
    ax.set_title("(%s) t = %.2f s" % (labels[min(k, 2)], p["t"]), fontsize=9, loc="left")
axes[0].legend(fontsize=7, loc="upper right")
axes[-1].set_xlabel("x (m)")
fig.colorbar(sc, ax=axes, label="grain speed (m/s)", shrink=0.8)
fig.savefig(os.path.join(root, "landslide.png"), dpi=120)
)PY";

constexpr const char* kParaviewScript = R"PY(# Opens a landslide run in ParaView on one time axis: soil (SPH) by plastic strain rate, grains as their
# ellipsoids (Tensor Glyph on shape_tensor), the slip surface, the run-out walls and the deposit region.
# Written by landslide. Run: paraview --script=DIR/landslide.py   (or pvbatch DIR/landslide.py)
import os
from paraview.simple import *
root = os.path.dirname(os.path.abspath(__file__))
view = GetActiveViewOrCreate("RenderView")
sph = PVDReader(registrationName="soil (SPH)", FileName=os.path.join(root, "sph.pvd"))
d = Show(sph, view); d.SetRepresentationType("Point Gaussian"); d.GaussianRadius = 0.2
ColorBy(d, ("POINTS", "plastic_strain_rate"))
parts = [sph]
if os.path.exists(os.path.join(root, "dem.pvd")):
    dem = PVDReader(registrationName="grains (DEM)", FileName=os.path.join(root, "dem.pvd"))
    glyph = TensorGlyph(registrationName="grain ellipsoids", Input=dem, GlyphType="Sphere")
    glyph.Tensors = ["POINTS", "shape_tensor"]
    glyph.ExtractEigenvalues = 0
    g = Show(glyph, view); ColorBy(g, ("POINTS", "velocity", "Magnitude"))
    parts.append(dem)
for name, label in (("walls.vtp", "run-out walls"), ("analysis/slip_surface.vtp", "slip surface"),
                    ("analysis/mobilised_region.vtp", "mobilised region")):
    path = os.path.join(root, name)
    if os.path.exists(path):
        r = XMLPolyDataReader(registrationName=label, FileName=path)
        s = Show(r, view); s.DiffuseColor = [0.2, 0.2, 0.2] if name == "walls.vtp" else [0.9, 0.1, 0.1]
        if name == "walls.vtp": s.Opacity = 0.4
        parts.append(r)
GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
view.CameraPosition = [25, 5, 80]; view.CameraFocalPoint = [25, 5, 0]; view.CameraViewUp = [0, 1, 0]
ResetCamera(view)
Render(view)
)PY";
}  // namespace

bool writeLandslideFigure(const RunContext& c) {
  const TransitionArtifact& t = *c.transition;
  const RunoutArtifact& a = *c.runout;
  std::ostringstream pts;
  pts << "panel,time_s,x_m,y_m,size_m,speed_m_s\n";
  for (std::size_t k = 0; k < a.figure_states.size(); ++k) {
    const auto& [time, g] = a.figure_states[k];
    for (std::size_t i = 0; i < g.size(); ++i)
      pts << k << "," << time << "," << g.position[i].x() << "," << g.position[i].y() << ","
          << 2.0 * g.shape[i].equivalentRadius() << "," << g.velocity[i].norm() << "\n";
  }
  std::ostringstream lines;
  lines << "line,x_m,y_m\n";
  for (const auto& q : t.slip.points) lines << "slip_surface," << q.x << "," << q.y << "\n";
  for (const auto& q : t.ground.profile) lines << "runout_ground," << q.x << "," << q.y << "\n";
  const auto& surface = std::get<Polyline>(c.scene.value("geometry.surface"));
  for (const auto& [x, y] : surface) lines << "original_slope," << x << "," << y << "\n";
  fs::create_directories(c.dir / "analysis");
  writeFileAtomically(c.dir / "analysis" / "figure6.csv", pts.str());
  writeFileAtomically(c.dir / "analysis" / "figure6_lines.csv", lines.str());
  return runPlotScript(c.dir, "plot_landslide.py", kFigureScript, c.dir / "landslide.png");
}

void writeParaviewScript(const RunContext& c) { writeFileAtomically(c.dir / "landslide.py", kParaviewScript); }

}  // namespace landslide::app
