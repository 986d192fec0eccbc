#include "RunAnalysis.hpp"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "AtomicFile.hpp"
#include "VtuWriter.hpp"
#include "DemScene.hpp"
#include "Scene.hpp"
#include "vtkLandslideDepositFront.h"
#include "vtkLandslideDepositGeometry.h"
#include "vtkLandslidePlasticStrainField.h"
#include "vtkLandslideRunout.h"
#include "vtkLandslideSlipSurface.h"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {

struct Snapshot {
  double time;
  fs::path file;
};

std::vector<Snapshot> readCollection(const fs::path& run, const char* collection = "sph.pvd") {
  const fs::path pvd = run / collection;
  std::ifstream in(pvd);
  if (!in) throw std::runtime_error(pvd.string() + ": no such file (is " + run.string() + " a landslide run?)");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::vector<Snapshot> out;
  const std::regex entry(R"re(timestep="([^"]+)"[^>]*file="([^"]+)")re");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), entry); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), run / (*it)[2].str()});
  if (out.empty()) throw std::runtime_error(pvd.string() + ": lists no snapshots");
  return out;
}

vtkSmartPointer<vtkUnstructuredGrid> readSnapshot(const fs::path& file) {
  if (!fs::exists(file)) throw std::runtime_error(file.string() + ": missing snapshot");
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  if (!grid || grid->GetNumberOfPoints() == 0) throw std::runtime_error(file.string() + ": unreadable snapshot");
  return grid;
}

double field(vtkDataObject* d, const char* name) {
  vtkDataArray* a = d->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : NAN;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// A count the filters give as a double (null where a filter gave none).
nlohmann::json count(double v) {
  return std::isfinite(v) && v >= 0 ? nlohmann::json(static_cast<std::size_t>(v)) : nlohmann::json(nullptr);
}

template <class Writer, class Data>
void writeXml(Data* data, const fs::path& path) {
  vtkNew<Writer> w;
  writeXmlFile(w, data, path);  // inline: readable by Debian 12's ParaView (see VtuWriter.hpp)
}

// A landslide's DEM deposit (RUN/dem.pvd beside sph.pvd): its front by the solver's rule on the last
// snapshot, and the run-out beyond the slip surface's lower exit that summary.json gives. Null where the
// snapshot predates the field data the filter reads (slice_thickness_m, grain_size_m).
nlohmann::json demDepositOf(const fs::path& run, std::optional<double> front_thickness) {
  const Snapshot s = readCollection(run, "dem.pvd").back();
  vtkSmartPointer<vtkUnstructuredGrid> grains = readSnapshot(s.file);
  if (!std::isfinite(field(grains, "slice_thickness_m")) || !std::isfinite(field(grains, "grain_size_m")))
    return nullptr;
  nlohmann::json runout;
  if (std::ifstream in(run / "summary.json"); in) {
    const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
    if (summary.is_object() && summary.contains("runout")) runout = summary["runout"];
  }
  vtkNew<vtkLandslideDepositFront> f;
  f->SetInputData(grains);
  // The run's own effective thickness (max(d/4, runout.front_thickness)) unless another is asked for.
  f->SetMinThickness(front_thickness.value_or(runout.value("front_thickness_m", 0.0)));
  f->Update();
  const double x = field(f->GetOutput(), "front_x_m");
  nlohmann::json d = {{"source", s.file.string()},
                      {"time_s", s.time},
                      {"front_x_m", number(x)},
                      {"front_thickness_m", number(field(f->GetOutput(), "front_thickness_m"))},
                      {"detached_particles", count(field(f->GetOutput(), "detached_particles"))}};
  if (runout.contains("lower_exit_x_m")) {
    d["lower_exit_x_m"] = runout["lower_exit_x_m"];
    d["runout_distance_m"] = number(x - runout["lower_exit_x_m"].get<double>());
  }
  return d;
}

}  // namespace

nlohmann::json analyzeRun(const fs::path& run, const fs::path& out, std::optional<double> front_thickness) {
  const std::vector<Snapshot> snaps = readCollection(run);
  vtkSmartPointer<vtkUnstructuredGrid> last = readSnapshot(snaps.back().file);
  fs::create_directories(out);

  const double h = field(last, "smoothing_length_m");
  const double dx = field(last, "spacing_m");
  double b[6];
  last->GetBounds(b);
  vtkNew<vtkLandslidePlasticStrainField> strain;
  strain->SetInputData(last);
  const double cell = std::isfinite(h) && h > 0 ? 0.5 * h : 0.25;
  auto dim = [&](int d) { return std::clamp(static_cast<int>((b[2 * d + 1] - b[2 * d] + 2 * h) / cell) + 1, 2, 2000); };
  strain->SetSampleDimensions(dim(0), dim(1), b[5] - b[4] > 1e-9 ? dim(2) : 1);
  strain->Update();
  writeXml<vtkXMLImageDataWriter>(strain->GetOutput(), out / "plastic_strain.vti");

  vtkNew<vtkLandslideSlipSurface> slip;
  slip->SetInputData(last);
  slip->Update();
  vtkPolyData* surface = slip->GetOutput(0);
  writeXml<vtkXMLPolyDataWriter>(surface, out / "slip_surface.vtp");
  writeXml<vtkXMLPolyDataWriter>(slip->GetOutput(1), out / "mobilised_mass.vtp");

  vtkNew<vtkLandslideDepositGeometry> deposit;
  deposit->SetInputData(last);
  double base = b[2] - 0.5 * (std::isfinite(dx) ? dx : 0.0);
  deposit->SetBase(base);
  deposit->Update();
  writeXml<vtkXMLPolyDataWriter>(deposit->GetOutput(), out / "deposit.vtp");

  nlohmann::json front = nlohmann::json::array();
  nlohmann::json final_runout;
  for (const Snapshot& s : snaps) {
    vtkSmartPointer<vtkUnstructuredGrid> g = &s == &snaps.back() ? last : readSnapshot(s.file);
    vtkNew<vtkLandslideRunout> runout;
    runout->SetInputData(g);
    runout->Update();
    vtkTable* t = runout->GetOutput();
    front.push_back({{"time_s", s.time},
                     {"front_x_m", number(field(t, "front_x_m"))},
                     {"runout_distance_m", number(field(t, "runout_distance_m"))}});
    final_runout = {{"runout_distance_m", number(field(t, "runout_distance_m"))},
                    {"travel_angle_deg", number(field(t, "travel_angle_deg"))},
                    {"fall_height_m", number(field(t, "fall_height_m"))},
                    {"reach_m", number(field(t, "reach_m"))},
                    {"mass_fraction_beyond_toe", number(field(t, "mass_fraction_beyond_toe"))}};
  }

  const bool found = field(surface, "found") > 0.5;
  nlohmann::json a = {
      {"source", snaps.back().file.string()},
      {"time_s", snaps.back().time},
      {"slip_surface",
       {{"found", found},
        {"max_depth_m", number(field(surface, "max_depth_m"))},
        {"length_m", number(field(surface, "length_m"))},
        {"area_m2", number(field(surface, "area_m2"))},
        {"peak_plastic_strain_rate", number(field(surface, "peak_value"))},
        {"fit_circle",
         {{"xc", number(field(surface, "fit_xc"))},
          {"yc", number(field(surface, "fit_yc"))},
          {"radius", number(field(surface, "fit_radius"))}}}}},
      {"mobilised_volume_m3", number(field(surface, "mobilised_volume_m3"))},
      {"runout_distance_m", final_runout["runout_distance_m"]},
      {"travel_angle_deg", final_runout["travel_angle_deg"]},
      {"runout", final_runout},
      {"front_over_time", front},
      {"deposit",
       {{"volume_m3", number(field(deposit->GetOutput(), "volume_m3"))},
        {"particle_volume_m3", number(field(deposit->GetOutput(), "particle_volume_m3"))},
        {"max_thickness_m", number(field(deposit->GetOutput(), "max_thickness_m"))},
        {"length_m", number(field(deposit->GetOutput(), "length_m"))},
        {"com_travel_m", number(field(deposit->GetOutput(), "com_travel_m"))}}},
      {"plane_strain_note", "volumes and areas are per metre of width when dimension is 2"},
  };
  if (fs::exists(run / "dem.pvd")) a["dem_deposit"] = demDepositOf(run, front_thickness);
  writeFileAtomically(out / "analysis.json", a.dump(2) + "\n");
  return a;
}

nlohmann::json analyzeDemRun(const fs::path& run, const fs::path& out, std::optional<double> front_thickness) {
  const std::vector<Snapshot> snaps = readCollection(run, "dem.pvd");
  const fs::path scene_file = run / "scene.yaml";
  const Scene scene = Scene::load(scene_file.string(), {});
  const DemSetupSettings ds = demSetupSettingsFrom(scene, scene_file);
  const bool column = ds.setup == "column_collapse";
  const double L0 = ds.column_width;
  const double thickness = front_thickness.value_or(ds.front_thickness);
  // The solver's own rule (coupling::depositFront through the filter), with the run's grain size and
  // slice, so that the run's front_thickness reproduces its summary.json.
  auto measure = [&](vtkUnstructuredGrid* g) {
    vtkNew<vtkLandslideDepositFront> f;
    f->SetInputData(g);
    f->SetGrainSize(ds.particles.diameter);
    f->SetSliceThickness(ds.slice_thickness);
    f->SetMinThickness(thickness);
    if (column) f->SetInitialLength(L0);
    f->Update();
    if (f->GetOutput()->GetNumberOfColumns() == 0)
      throw std::runtime_error("a snapshot of " + run.string() + "/dem.pvd holds no DEM grains (semi_axes, "
                               "blockiness and orientation, or equivalent_diameter)");
    return vtkSmartPointer<vtkTable>(f->GetOutput());
  };
  nlohmann::json front = nlohmann::json::array();
  vtkSmartPointer<vtkTable> last;
  for (const Snapshot& s : snaps) {
    last = measure(readSnapshot(s.file));
    nlohmann::json row = {{"time_s", s.time}, {"front_x_m", number(field(last, "front_x_m"))}};
    if (column) row["normalised"] = number(field(last, "normalised_runout"));
    front.push_back(row);
  }
  nlohmann::json a = {{"source", snaps.back().file.string()},
                      {"time_s", snaps.back().time},
                      {"setup", ds.setup},
                      {"front_over_time", front},
                      {"deposit",
                       {{"final_height_m", number(field(last, "final_height_m"))},
                        {"detached_particles", count(field(last, "detached_particles"))}}}};
  // The last snapshot's front as the solver's summary reports it (one builder of those keys for both).
  coupling::DepositFront f;
  f.x = field(last, "front_x_m");
  f.thickness = field(last, "front_thickness_m");
  a["runout"] = column ? columnRunout(f, ds)
                       : nlohmann::json{{"final_length_m", number(f.x)}, {"front_thickness_m", f.thickness}};
  // Written only once every snapshot is measured: a run with a missing snapshot leaves nothing behind.
  fs::create_directories(out);
  writeFileAtomically(out / "analysis.json", a.dump(2) + "\n");
  return a;
}

}  // namespace landslide::app
