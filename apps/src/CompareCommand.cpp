// `landslide compare RUN REFERENCE`: a landslide deposit against a stored reference (regression checks
// on deposit shape). The reference directory holds reference.json (the figures, the tolerances and how
// it was made) and deposit_profile.csv; `--make-reference` writes one from a run.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "AtomicFile.hpp"
#include "Commands.hpp"

namespace fs = std::filesystem;

namespace landslide::app {

namespace {
struct Profile {
  std::vector<double> x, t;
  double at(double q) const {  // thickness, 0 outside the deposit
    if (x.empty() || q < x.front() || q > x.back()) return 0.0;
    for (std::size_t i = 1; i < x.size(); ++i)
      if (q <= x[i]) {
        const double f = (q - x[i - 1]) / (x[i] - x[i - 1]);
        return t[i - 1] + f * (t[i] - t[i - 1]);
      }
    return t.back();
  }
};

Profile readProfile(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": no such file");
  Profile p;
  std::string line;
  std::getline(in, line);
  if (line.rfind("x_m,thickness_m", 0) != 0)
    throw std::runtime_error(file.string() + ": not a deposit profile (expected the header x_m,thickness_m,...)");
  while (std::getline(in, line)) {
    double x, t;
    if (std::sscanf(line.c_str(), "%lf,%lf", &x, &t) == 2) p.x.push_back(x), p.t.push_back(t);
  }
  if (p.x.size() < 2) throw std::runtime_error(file.string() + ": fewer than two profile rows");
  return p;
}

nlohmann::json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": no such file");
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

double number(const nlohmann::json& j, const char* a, const char* b, const fs::path& where) {
  if (!j.contains(a) || !j[a].contains(b) || !j[a][b].is_number())
    throw std::runtime_error(where.string() + ": no number " + a + "." + b +
                             " (is it a landslide run with runout.method: dem that reached the deposit?)");
  return j[a][b].get<double>();
}
}  // namespace

int compareCommand(const CompareOptions& o) {
  const fs::path run(o.run), ref(o.reference);
  try {
    const nlohmann::json s = readJson(run / "summary.json");
    const Profile mine = readProfile(run / "analysis" / "deposit_profile.csv");
    const double runout = number(s, "runout", "distance_m", run / "summary.json");
    const double travel = number(s, "runout", "travel_angle_deg", run / "summary.json");
    const double fraction = number(s, "deposit", "fraction_on_slip_plane", run / "summary.json");
    if (o.make_reference) {
      if (fs::exists(ref) && !o.force) {
        std::cerr << "error: " << ref.string() << " already exists; pass --force to overwrite it\nlandslide: nothing was written\n";
        return kExitBadInput;
      }
      fs::create_directories(ref);
      fs::copy_file(run / "analysis" / "deposit_profile.csv", ref / "deposit_profile.csv",
                    fs::copy_options::overwrite_existing);
      const nlohmann::json r = {
          {"made_by", "landslide compare --make-reference from " + fs::absolute(run).string() + " (scene " +
                          s.value("scene_file", "?") + ", version " + s.value("version", "?") + ")"},
          {"runout_distance_m", runout},
          {"travel_angle_deg", travel},
          {"fraction_on_slip_plane", fraction},
          {"tolerances",
           {{"profile_max_m", 0.5}, {"profile_rms_m", 0.2}, {"runout_distance_m", 1.0}, {"travel_angle_deg", 1.0},
            {"fraction_on_slip_plane", 0.05}}}};
      writeFileAtomically(ref / "reference.json", r.dump(2) + "\n");
      std::cout << "reference written: " << (ref / "reference.json").string() << "\n";
      return kExitOk;
    }
    const nlohmann::json r = readJson(ref / "reference.json");
    const Profile theirs = readProfile(ref / "deposit_profile.csv");
    const auto& tol = r.at("tolerances");
    // Height profile differences over both profiles' x.
    std::vector<double> xs = mine.x;
    xs.insert(xs.end(), theirs.x.begin(), theirs.x.end());
    double dmax = 0.0, sum2 = 0.0;
    for (const double x : xs) {
      const double d = std::abs(mine.at(x) - theirs.at(x));
      dmax = std::max(dmax, d);
      sum2 += d * d;
    }
    const double rms = std::sqrt(sum2 / xs.size());
    // A row compares a value with the reference's (or, for the profile, only reports the difference).
    struct Row {
      const char* name;
      std::optional<double> value, reference;
      double difference, tolerance;
    };
    auto figure = [&](const char* name, double value, const char* key) {
      const double ref_value = r.at(key).get<double>();
      return Row{name, value, ref_value, std::abs(value - ref_value), tol.at(key).get<double>()};
    };
    const std::vector<Row> rows = {
        {"profile largest difference (m)", std::nullopt, std::nullopt, dmax, tol.at("profile_max_m").get<double>()},
        {"profile RMS difference (m)", std::nullopt, std::nullopt, rms, tol.at("profile_rms_m").get<double>()},
        figure("run-out distance (m)", runout, "runout_distance_m"),
        figure("travel angle (deg)", travel, "travel_angle_deg"),
        figure("fraction on slip plane", fraction, "fraction_on_slip_plane")};
    bool all = true;
    std::printf("%-32s %12s %12s %12s %12s  %s\n", "quantity", "run", "reference", "difference", "tolerance", "");
    for (const Row& row : rows) {
      const bool ok = row.difference <= row.tolerance;
      all = all && ok;
      char value[32] = "", reference[32] = "";
      if (row.value) std::snprintf(value, sizeof value, "%.4g", *row.value);
      if (row.reference) std::snprintf(reference, sizeof reference, "%.4g", *row.reference);
      std::printf("%-32s %12s %12s %12.4g %12.4g  %s\n", row.name, value, reference, row.difference, row.tolerance,
                  ok ? "ok" : "FAIL");
    }
    std::printf("%s\n", all ? "compare: all within tolerance" : "compare: some differences exceed their tolerance");
    return all ? kExitOk : kExitRunFailed;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "error: " << (ref / "reference.json").string() << ": " << e.what()
              << "; allowed: runout_distance_m, travel_angle_deg, fraction_on_slip_plane and tolerances "
                 "{profile_max_m, profile_rms_m, runout_distance_m, travel_angle_deg, fraction_on_slip_plane}\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace landslide::app
