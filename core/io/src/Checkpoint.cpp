#include "landslide/io/Checkpoint.hpp"

#include "DemStateIo.hpp"
#include "Hdf5File.hpp"

namespace landslide::io {

using namespace detail;

namespace {

constexpr const char* kFormatName = "landslide-checkpoint";
// The DEM runs' own format before version 2 of this one: a DEM state at the root.
constexpr const char* kLegacyDemFormatName = "landslide-dem-checkpoint";

std::vector<double> flatten(const std::vector<Mat3>& v) {
  std::vector<double> out(9 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 9; ++k) out[9 * i + k] = v[i](k / 3, k % 3);
  return out;
}

// The SPH state's datasets at the root of the file (as in version 1).
void writeSphState(hid_t f, const SolverState& s) {
  writeString(f, "stage", s.stage);
  writeScalar(f, "time", H5T_NATIVE_DOUBLE, s.time);
  writeScalar(f, "step", H5T_NATIVE_UINT64, s.step);
  writeScalar(f, "stage_complete", H5T_NATIVE_INT, s.stage_complete ? 1 : 0);
  writeScalar(f, "stage_start", H5T_NATIVE_DOUBLE, s.stage_start);
  writeScalar(f, "quiet_since", H5T_NATIVE_DOUBLE, s.quiet_since);
  writeScalar(f, "equilibrium_time", H5T_NATIVE_DOUBLE, s.equilibrium_time);
  writeScalar(f, "next_history", H5T_NATIVE_DOUBLE, s.next_history);
  writeScalar(f, "next_output", H5T_NATIVE_DOUBLE, s.next_output);
  writeScalar(f, "detector_start", H5T_NATIVE_DOUBLE, s.detector_start);
  writeScalar(f, "detector_critical_seen", H5T_NATIVE_INT, s.detector_critical_seen ? 1 : 0);
  const hsize_t n = s.position.size();
  writeDataset(f, "id", H5T_NATIVE_INT64, s.id.data(), n, 1);
  writeDataset(f, "kind", H5T_NATIVE_UINT8, s.kind.data(), n, 1);
  for (const auto& [name, v] : {std::pair{"position", &s.position}, {"initial_position", &s.initial_position},
                                {"stage_reference", &s.stage_reference}, {"velocity", &s.velocity},
                                {"acceleration", &s.acceleration}})
    writeVec3s(f, name, *v);
  writeDataset(f, "stress", H5T_NATIVE_DOUBLE, flatten(s.stress).data(), n, 9);
  for (const auto& [name, v] : {std::pair{"mass", &s.mass}, {"density", &s.density},
                                {"plastic_strain", &s.plastic_strain},
                                {"plastic_strain_rate", &s.plastic_strain_rate},
                                {"von_mises_plastic_strain", &s.von_mises_plastic_strain}})
    writeDataset(f, name, H5T_NATIVE_DOUBLE, v->data(), n, 1);
  const hsize_t m = s.detector_times.size();
  if (m > 0) {
    writeDataset(f, "detector_times", H5T_NATIVE_DOUBLE, s.detector_times.data(), m, 1);
    writeDataset(f, "detector_speeds", H5T_NATIVE_DOUBLE, s.detector_speeds.data(), m, 1);
    writeDataset(f, "detector_displacements", H5T_NATIVE_DOUBLE, s.detector_displacements.data(), m, 1);
  }
}

SolverState readSphState(hid_t f, const std::filesystem::path& path) {
  SolverState s;
  s.stage = readString(f, path, "stage");
  s.time = readScalar<double>(f, path, "time", H5T_NATIVE_DOUBLE);
  s.step = readScalar<std::uint64_t>(f, path, "step", H5T_NATIVE_UINT64);
  s.stage_complete = readScalar<int>(f, path, "stage_complete", H5T_NATIVE_INT) != 0;
  s.stage_start = readScalar<double>(f, path, "stage_start", H5T_NATIVE_DOUBLE);
  s.quiet_since = readScalar<double>(f, path, "quiet_since", H5T_NATIVE_DOUBLE);
  s.equilibrium_time = readScalar<double>(f, path, "equilibrium_time", H5T_NATIVE_DOUBLE);
  s.next_history = readScalar<double>(f, path, "next_history", H5T_NATIVE_DOUBLE);
  s.next_output = readScalar<double>(f, path, "next_output", H5T_NATIVE_DOUBLE);
  s.detector_start = readScalar<double>(f, path, "detector_start", H5T_NATIVE_DOUBLE);
  s.detector_critical_seen = readScalar<int>(f, path, "detector_critical_seen", H5T_NATIVE_INT) != 0;

  const hsize_t n = datasetRows(f, "position");
  if (n == 0) throw CheckpointError(path.string() + ": checkpoint holds no particles");
  readDataset(f, path, "id", H5T_NATIVE_INT64, s.id, n, 1);
  readDataset(f, path, "kind", H5T_NATIVE_UINT8, s.kind, n, 1);
  readVec3s(f, path, "position", s.position, n);
  readVec3s(f, path, "initial_position", s.initial_position, n);
  readVec3s(f, path, "stage_reference", s.stage_reference, n);
  readVec3s(f, path, "velocity", s.velocity, n);
  readVec3s(f, path, "acceleration", s.acceleration, n);
  {
    std::vector<double> flat;
    readDataset(f, path, "stress", H5T_NATIVE_DOUBLE, flat, n, 9);
    s.stress.resize(n);
    for (hsize_t i = 0; i < n; ++i)
      for (int k = 0; k < 9; ++k) s.stress[i](k / 3, k % 3) = flat[9 * i + k];
  }
  readDataset(f, path, "mass", H5T_NATIVE_DOUBLE, s.mass, n, 1);
  readDataset(f, path, "density", H5T_NATIVE_DOUBLE, s.density, n, 1);
  readDataset(f, path, "plastic_strain", H5T_NATIVE_DOUBLE, s.plastic_strain, n, 1);
  readDataset(f, path, "plastic_strain_rate", H5T_NATIVE_DOUBLE, s.plastic_strain_rate, n, 1);
  readDataset(f, path, "von_mises_plastic_strain", H5T_NATIVE_DOUBLE, s.von_mises_plastic_strain, n, 1);
  if (const hsize_t m = datasetRows(f, "detector_times"); m > 0) {
    readDataset(f, path, "detector_times", H5T_NATIVE_DOUBLE, s.detector_times, m, 1);
    readDataset(f, path, "detector_speeds", H5T_NATIVE_DOUBLE, s.detector_speeds, m, 1);
    readDataset(f, path, "detector_displacements", H5T_NATIVE_DOUBLE, s.detector_displacements, m, 1);
  }
  return s;
}

}  // namespace

void writeCheckpoint(const std::filesystem::path& path, const Checkpoint& c) {
  if (!c.sph && !c.pipeline) throw CheckpointError(path.string() + ": a checkpoint needs an SPH or a DEM state");
  writeFileImage(path, [&](hid_t f) {
    writeString(f, "format", kFormatName);
    writeScalar(f, "format_version", H5T_NATIVE_INT, c.format_version);
    writeString(f, "software_version", c.software_version);
    writeString(f, "scene", c.scene_yaml);
    if (c.sph) writeSphState(f, *c.sph);
    if (c.pipeline) {
      const Handle g = createGroup(f, "pipeline");
      writeString(g.get(), "phase", c.pipeline->phase);
      writeText(g.get(), "record", c.pipeline->record);
      writeDemState(createGroup(g.get(), "dem").get(), c.pipeline->dem);
      writeScalar(g.get(), "kept_count", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(c.pipeline->kept.size()));
      for (std::size_t k = 0; k < c.pipeline->kept.size(); ++k)
        writeDemState(createGroup(g.get(), ("kept_" + std::to_string(k)).c_str()).get(), c.pipeline->kept[k]);
    }
  });
}

Checkpoint readCheckpoint(const std::filesystem::path& path) {
  const OpenedCheckpoint opened = openCheckpoint(path);
  const bool legacy_dem = opened.format == kLegacyDemFormatName;
  if (opened.format != kFormatName && !legacy_dem)
    throw CheckpointError(path.string() + ": an HDF5 file, but not a landslide checkpoint (format '" + opened.format + "')");
  const hid_t f = opened.file.get();
  Checkpoint c;
  c.format_version = readScalar<int>(f, path, "format_version", H5T_NATIVE_INT);
  const int newest = legacy_dem ? 1 : kCheckpointFormatVersion;
  if (c.format_version < 1 || c.format_version > newest)
    throw CheckpointError(path.string() + ": checkpoint format version " + std::to_string(c.format_version) +
                          ", this landslide reads versions 1 to " + std::to_string(newest));
  c.software_version = readString(f, path, "software_version");
  c.scene_yaml = readString(f, path, "scene");
  if (legacy_dem) {
    // A DEM run's state at the root, the phase in the driver's progress.
    PipelineCheckpoint p;
    p.dem = readDemState(f, path);
    p.phase = p.dem.progress.phase;
    c.pipeline = std::move(p);
    return c;
  }
  if (hasLink(f, "position")) c.sph = readSphState(f, path);
  if (hasLink(f, "pipeline")) {
    const Handle g = openGroup(f, path, "pipeline");
    PipelineCheckpoint p;
    p.phase = readString(g.get(), path, "phase");
    p.record = readText(g.get(), path, "record");
    p.dem = readDemState(openGroup(g.get(), path, "dem").get(), path);
    const auto kept = readScalar<std::uint64_t>(g.get(), path, "kept_count", H5T_NATIVE_UINT64);
    if (kept > 64) throw CheckpointError(path.string() + ": pipeline keeps " + std::to_string(kept) + " grain sets (at most 64)");
    for (std::uint64_t k = 0; k < kept; ++k)
      p.kept.push_back(readDemState(openGroup(g.get(), path, ("kept_" + std::to_string(k)).c_str()).get(), path));
    c.pipeline = std::move(p);
  }
  if (!c.sph && !c.pipeline) throw CheckpointError(path.string() + ": checkpoint holds no particles");
  return c;
}

}  // namespace landslide::io
