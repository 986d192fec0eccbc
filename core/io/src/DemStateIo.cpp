#include "DemStateIo.hpp"

#include "Hdf5File.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace landslide::io {

using namespace detail;

namespace {

// Contact records as columns: key, then tangential, rolling and normal (3 each).
void writeContacts(hid_t f, const std::string& prefix, const std::vector<dem::DemContactRecord>& records) {
  const hsize_t m = records.size();
  writeScalar(f, (prefix + "_count").c_str(), H5T_NATIVE_UINT64, static_cast<std::uint64_t>(m));
  if (m == 0) return;
  std::vector<std::uint64_t> keys(m);
  std::vector<double> history(9 * m);
  for (hsize_t k = 0; k < m; ++k) {
    keys[k] = records[k].key;
    const auto& h = records[k].history;
    for (int c = 0; c < 3; ++c) {
      history[9 * k + c] = h.tangential[c];
      history[9 * k + 3 + c] = h.rolling[c];
      history[9 * k + 6 + c] = h.normal[c];
    }
  }
  writeDataset(f, (prefix + "_keys").c_str(), H5T_NATIVE_UINT64, keys.data(), m, 1);
  writeDataset(f, (prefix + "_history").c_str(), H5T_NATIVE_DOUBLE, history.data(), m, 9);
}

std::vector<dem::DemContactRecord> readContacts(hid_t f, const std::filesystem::path& path, const std::string& prefix) {
  const auto m = readScalar<std::uint64_t>(f, path, (prefix + "_count").c_str(), H5T_NATIVE_UINT64);
  std::vector<dem::DemContactRecord> records;
  if (m == 0) return records;
  std::vector<std::uint64_t> keys;
  std::vector<double> history;
  readDataset(f, path, (prefix + "_keys").c_str(), H5T_NATIVE_UINT64, keys, m, 1);
  readDataset(f, path, (prefix + "_history").c_str(), H5T_NATIVE_DOUBLE, history, m, 9);
  records.resize(m);
  for (std::uint64_t k = 0; k < m; ++k) {
    if (k > 0 && keys[k] <= keys[k - 1])
      throw CheckpointError(path.string() + ": dataset '" + prefix + "_keys' is not sorted");
    records[k].key = keys[k];
    auto& h = records[k].history;
    for (int c = 0; c < 3; ++c) {
      h.tangential[c] = history[9 * k + c];
      h.rolling[c] = history[9 * k + 3 + c];
      h.normal[c] = history[9 * k + 6 + c];
    }
  }
  return records;
}

}  // namespace

namespace detail {

void writeDemState(hid_t f, const dem::DemState& s) {
  writeScalar(f, "time", H5T_NATIVE_DOUBLE, s.time);
  writeScalar(f, "time_step", H5T_NATIVE_DOUBLE, s.time_step);
  writeScalar(f, "rest_since", H5T_NATIVE_DOUBLE, s.rest_since);
  writeScalar(f, "peak_kinetic_energy", H5T_NATIVE_DOUBLE, s.peak_kinetic_energy);
  writeScalar(f, "step", H5T_NATIVE_UINT64, s.step);
  writeScalar(f, "forces_valid", H5T_NATIVE_INT, s.forces_valid ? 1 : 0);
  const dem::DemRunProgress& r = s.progress;
  writeString(f, "phase", r.phase);
  writeScalar(f, "next_history", H5T_NATIVE_DOUBLE, r.next_history);
  writeScalar(f, "next_output", H5T_NATIVE_DOUBLE, r.next_output);
  writeScalar(f, "settle_rest_reached", H5T_NATIVE_INT, r.settle_rest_reached ? 1 : 0);
  writeScalar(f, "settle_end_time", H5T_NATIVE_DOUBLE, r.settle_end_time);
  writeScalar(f, "release_time", H5T_NATIVE_DOUBLE, r.release_time);
  writeScalar(f, "initial_height", H5T_NATIVE_DOUBLE, r.initial_height);
  writeScalar(f, "runout_rest_reached", H5T_NATIVE_INT, r.runout_rest_reached ? 1 : 0);
  writeVec3s(f, "incline_start", {r.incline_start});

  const hsize_t n = s.position.size();
  writeScalar(f, "particle_count", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(n));
  if (n > 0) {
    writeDataset(f, "id", H5T_NATIVE_INT64, s.id.data(), n, 1);
    writeDataset(f, "blockiness", H5T_NATIVE_DOUBLE, s.blockiness.data(), n, 1);
    writeDataset(f, "mass", H5T_NATIVE_DOUBLE, s.mass.data(), n, 1);
    for (const auto& [name, v] :
         {std::pair{"semi_axes", &s.semi_axes}, {"inertia", &s.inertia}, {"position", &s.position},
          {"initial_position", &s.initial_position}, {"velocity", &s.velocity}, {"force", &s.force},
          {"torque", &s.torque}, {"angular_momentum", &s.angular_momentum},
          {"angular_velocity", &s.angular_velocity}})
      writeVec3s(f, name, *v);
    std::vector<double> q(4 * n);
    for (hsize_t i = 0; i < n; ++i)
      for (int k = 0; k < 4; ++k) q[4 * i + k] = s.orientation[i][k];
    writeDataset(f, "orientation", H5T_NATIVE_DOUBLE, q.data(), n, 4);
  }
  writeContacts(f, "pair_contacts", s.pair_contacts);
  writeContacts(f, "wall_contacts", s.wall_contacts);
  std::string names;
  for (const auto& w : s.wall_names) names += w + "\n";
  writeString(f, "wall_names", names);
  const hsize_t w = s.wall_active.size();
  writeScalar(f, "wall_count", H5T_NATIVE_UINT64, static_cast<std::uint64_t>(w));
  if (w > 0) writeDataset(f, "wall_active", H5T_NATIVE_UINT8, s.wall_active.data(), w, 1);
}

dem::DemState readDemState(hid_t f, const std::filesystem::path& path) {
  dem::DemState s;
  s.time = readScalar<double>(f, path, "time", H5T_NATIVE_DOUBLE);
  s.time_step = readScalar<double>(f, path, "time_step", H5T_NATIVE_DOUBLE);
  s.rest_since = readScalar<double>(f, path, "rest_since", H5T_NATIVE_DOUBLE);
  // Absent from checkpoints written before the peak-fraction rest criterion: the peak restarts there.
  if (H5Aexists(f, "peak_kinetic_energy") > 0)
    s.peak_kinetic_energy = readScalar<double>(f, path, "peak_kinetic_energy", H5T_NATIVE_DOUBLE);
  s.step = readScalar<std::uint64_t>(f, path, "step", H5T_NATIVE_UINT64);
  s.forces_valid = readScalar<int>(f, path, "forces_valid", H5T_NATIVE_INT) != 0;
  if (!(s.time_step > 0.0)) throw CheckpointError(path.string() + ": DEM state has no positive time step");
  dem::DemRunProgress& r = s.progress;
  r.phase = readString(f, path, "phase");
  r.next_history = readScalar<double>(f, path, "next_history", H5T_NATIVE_DOUBLE);
  r.next_output = readScalar<double>(f, path, "next_output", H5T_NATIVE_DOUBLE);
  r.settle_rest_reached = readScalar<int>(f, path, "settle_rest_reached", H5T_NATIVE_INT) != 0;
  r.settle_end_time = readScalar<double>(f, path, "settle_end_time", H5T_NATIVE_DOUBLE);
  r.release_time = readScalar<double>(f, path, "release_time", H5T_NATIVE_DOUBLE);
  r.initial_height = readScalar<double>(f, path, "initial_height", H5T_NATIVE_DOUBLE);
  r.runout_rest_reached = readScalar<int>(f, path, "runout_rest_reached", H5T_NATIVE_INT) != 0;
  {
    std::vector<Vec3> start;
    readVec3s(f, path, "incline_start", start, 1);
    r.incline_start = start[0];
  }

  const auto n = readScalar<std::uint64_t>(f, path, "particle_count", H5T_NATIVE_UINT64);
  if (n > 0) {
    readDataset(f, path, "id", H5T_NATIVE_INT64, s.id, n, 1);
    readDataset(f, path, "blockiness", H5T_NATIVE_DOUBLE, s.blockiness, n, 1);
    readDataset(f, path, "mass", H5T_NATIVE_DOUBLE, s.mass, n, 1);
    readVec3s(f, path, "semi_axes", s.semi_axes, n);
    readVec3s(f, path, "inertia", s.inertia, n);
    readVec3s(f, path, "position", s.position, n);
    readVec3s(f, path, "initial_position", s.initial_position, n);
    readVec3s(f, path, "velocity", s.velocity, n);
    readVec3s(f, path, "force", s.force, n);
    readVec3s(f, path, "torque", s.torque, n);
    readVec3s(f, path, "angular_momentum", s.angular_momentum, n);
    readVec3s(f, path, "angular_velocity", s.angular_velocity, n);
    std::vector<double> q;
    readDataset(f, path, "orientation", H5T_NATIVE_DOUBLE, q, n, 4);
    s.orientation.resize(n);
    for (std::uint64_t i = 0; i < n; ++i) s.orientation[i] = Eigen::Vector4d(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
  }
  s.pair_contacts = readContacts(f, path, "pair_contacts");
  s.wall_contacts = readContacts(f, path, "wall_contacts");
  const std::string names = readString(f, path, "wall_names");
  for (std::size_t a = 0, b; a < names.size(); a = b + 1) {
    b = names.find('\n', a);
    if (b == std::string::npos) b = names.size();
    s.wall_names.push_back(names.substr(a, b - a));
  }
  const auto w = readScalar<std::uint64_t>(f, path, "wall_count", H5T_NATIVE_UINT64);
  if (w != s.wall_names.size())
    throw CheckpointError(path.string() + ": DEM state names " + std::to_string(s.wall_names.size()) +
                          " walls but holds " + std::to_string(w));
  if (w > 0) readDataset(f, path, "wall_active", H5T_NATIVE_UINT8, s.wall_active, w, 1);
  return s;
}

}  // namespace detail

}  // namespace landslide::io
