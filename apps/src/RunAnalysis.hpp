#pragma once
// The Landslide filters run headless on a finished run: the SPH->DEM coupling step (slip surface and
// mobilised mass) and the post-processing users cite (plastic strain grid, deposit, run-out).
#include <filesystem>
#include <optional>
#include <nlohmann/json.hpp>

namespace landslide::app {

// Reads RUN/sph.pvd, applies the filters to the last snapshot (run-out to every snapshot) and writes
// OUT/slip_surface.vtp, OUT/mobilised_mass.vtp, OUT/plastic_strain.vti, OUT/deposit.vtp and
// OUT/analysis.json. Returns the analysis; throws std::runtime_error when RUN holds no readable run.
// A landslide run (dem.pvd beside sph.pvd) also gets `dem_deposit`: the grains' front on the last DEM
// snapshot by the solver's rule, the thinnest deposit counted `front_thickness` (m; default the run's).
nlohmann::json analyzeRun(const std::filesystem::path& run, const std::filesystem::path& out,
                          std::optional<double> front_thickness = std::nullopt);

// A DEM run (RUN/dem.pvd and its resolved RUN/scene.yaml): the deposit front of every snapshot by the
// solver's rule (vtkLandslideDepositFront over coupling::depositFront), the thinnest deposit counted
// `front_thickness` (m; default the run's runout.front_thickness), and for a column collapse the
// normalised run-out as summary.json reports it. Writes OUT/analysis.json.
nlohmann::json analyzeDemRun(const std::filesystem::path& run, const std::filesystem::path& out,
                             std::optional<double> front_thickness);

}  // namespace landslide::app
