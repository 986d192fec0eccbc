#pragma once
// Deterministic mutations of scene files for fuzzing the scene parser: deleted keys, wrong types,
// huge/negative/NaN numbers, broken YAML, bad geometry, unicode and invalid bytes.
#include <random>
#include <string>
#include <vector>

namespace landslide::testing {

class SceneMutator {
 public:
  explicit SceneMutator(std::uint32_t seed) : rng_(seed) {}

  std::string mutate(const std::string& scene) {
    std::string s = scene;
    const int rounds = 1 + pick(3);
    for (int r = 0; r < rounds; ++r) s = once(s);
    return s;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::vector<std::string> lines(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= s.size(); ++i)
      if (i == s.size() || s[i] == '\n') {
        out.push_back(s.substr(start, i - start));
        start = i + 1;
      }
    return out;
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& l : v) s += l + "\n";
    return s;
  }

  std::string value() {
    static const std::vector<std::string> values = {
        "-1", "0", "1e308", "-1e308", ".nan", ".inf", "-.inf", "1e-300", "abc", "\"3000\"", "[]", "{}",
        "[1, 2]", "[[0, 1]]", "[[0, 10], [0, 5]]", "[[5, 1], [0, 2]]", "[[0, -5], [10, -5]]", "true", "~", "''",
        "\xc3\xb1\xe2\x82\xac\xf0\x9f\x92\xa5", "\xff\xfe", "99999999999999999999", "0x10", "1_000", "3,5",
        std::string(5000, 'x'), "[[0, 10], [15, 10], [15, 10], [50, 0]]", "{a: 1}", "- 1", "0.5", "90", "2", "3"};
    return values[pick(static_cast<int>(values.size()))];
  }

  std::string once(const std::string& s) {
    std::vector<std::string> ls = lines(s);
    if (ls.empty()) return value();
    const int i = pick(static_cast<int>(ls.size()));
    std::string& line = ls[i];
    switch (pick(10)) {
      case 0:  // delete a key (line)
        ls.erase(ls.begin() + i);
        return join(ls);
      case 1:
      case 2: {  // replace a value
        const auto colon = line.find(':');
        if (colon != std::string::npos) line = line.substr(0, colon + 1) + " " + value();
        return join(ls);
      }
      case 3: {  // rename a key
        const auto colon = line.find(':');
        if (colon != std::string::npos && colon > 0) line.insert(colon, std::string(1, "xyz_q"[pick(5)]));
        return join(ls);
      }
      case 4: {  // break the syntax
        static const char* junk[] = {":", "[", "]", "{", "}", "\t", "\"", "'", "- ", "&a", "*a", "!!int ", "%", "@"};
        line.insert(line.empty() ? 0 : pick(static_cast<int>(line.size())), junk[pick(14)]);
        return join(ls);
      }
      case 5:  // truncate the file
        return s.substr(0, pick(static_cast<int>(s.size()) + 1));
      case 6:  // duplicate a line
        ls.insert(ls.begin() + i, line);
        return join(ls);
      case 7: {  // re-indent a line
        line = (pick(2) ? "  " : "") + line.substr(line.find_first_not_of(' ') == std::string::npos
                                                       ? 0
                                                       : line.find_first_not_of(' '));
        return join(ls);
      }
      case 8:  // an unknown or misplaced key
        ls.insert(ls.begin() + i, pick(2) ? "  cohesoin: 3000" : "material.cohesion: 1");
        return join(ls);
      default: {  // invalid bytes or unicode anywhere
        static const std::string bytes[] = {"\xff", "\xc3\x28", "\xe2\x82\xac", "\x00", "\xf0\x9f\x92\xa5", "\r"};
        line.insert(line.empty() ? 0 : pick(static_cast<int>(line.size())), bytes[pick(6)]);
        return join(ls);
      }
    }
  }

  std::mt19937 rng_;
};

}  // namespace landslide::testing
