// Every scene key in the schema is documented in data/scenes/README.md, with the schema's default,
// choices and range.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <regex>
#include <sstream>

#include "CommandRunner.hpp"
#include "SceneSchema.hpp"

TEST(SceneDocs, EveryKeyIsDocumented) {
  const std::string doc = landslide::testing::readAll(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/README.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& k : landslide::app::sceneKeys())
    EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos) << k.path << " is not documented";
}

namespace {
std::string trim(std::string s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}
std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}
std::optional<double> number(const std::string& s) {
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    return used == s.size() ? std::optional<double>(v) : std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}
bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(a)); }
}  // namespace

// The table rows of data/scenes/README.md say what the schema enforces: each documented default is the
// schema's, each choice is listed, and a range written as an interval ("[a, b)", "(0, 0.3]") or a bound
// ("> 0", "≥ 0") has the schema's bounds and their inclusivity.
TEST(SceneDocs, DocumentedDefaultsChoicesAndRangesAreTheSchemas) {
  const std::string doc = landslide::testing::readAll(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/README.md");
  std::istringstream lines(doc);
  std::string line;
  int rows = 0, ranges = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::size_t from = 1;
    for (std::size_t bar; (bar = line.find(" | ", from)) != std::string::npos; from = bar + 3)
      cells.push_back(line.substr(from, bar - from));
    cells.push_back(line.substr(from, line.rfind('|') - from));
    if (cells.size() < 4) continue;
    const std::string key = unquote(cells[0]);
    const landslide::app::KeySpec* k = landslide::app::findKey(key);
    if (!k) continue;  // a row of another table (outputs, summary keys)
    ++rows;
    const std::string documented = unquote(cells[1]), schema = unquote(k->default_yaml);
    const auto dn = number(documented), sn = number(schema);
    if (dn && sn) EXPECT_TRUE(close(*dn, *sn)) << key << ": README default " << documented << ", schema " << schema;
    else if (schema == "~")  // derived from another key: the README says from which ("= `friction_angle`")
      EXPECT_EQ(documented.rfind("= `", 0), 0u) << key << ": a derived default must say what it equals";
    else EXPECT_EQ(documented, schema) << key << ": README default and schema default differ";
    const std::string allowed = trim(cells[2]);
    for (const auto& c : k->choices)
      EXPECT_NE(allowed.find("`" + c + "`"), std::string::npos) << key << ": choice '" << c << "' not documented";
    // An interval "[a, b]" / "(a, b)" at the start of the column, or a lower bound "> a" / "≥ a".
    std::smatch m;
    static const std::regex interval(R"(^([\[\(])\s*(-?[0-9.eE+-]+)\s*,\s*(-?[0-9.eE+-]+)\s*([\]\)]))");
    static const std::regex lower(R"(^(>|≥|>=)\s*(-?[0-9.eE+-]+))");
    if (std::regex_search(allowed, m, interval)) {
      ++ranges;
      ASSERT_TRUE(k->min && k->max) << key << ": README gives an interval, the schema has no two bounds";
      EXPECT_TRUE(close(std::stod(m[2]), *k->min)) << key << ": README lower bound " << m[2] << ", schema " << *k->min;
      EXPECT_TRUE(close(std::stod(m[3]), *k->max)) << key << ": README upper bound " << m[3] << ", schema " << *k->max;
      EXPECT_EQ(m[1] == "[", k->min_inclusive) << key << ": lower bound inclusivity";
      EXPECT_EQ(m[4] == "]", k->max_inclusive) << key << ": upper bound inclusivity";
    } else if (std::regex_search(allowed, m, lower)) {
      ++ranges;
      ASSERT_TRUE(k->min.has_value()) << key << ": README gives a lower bound, the schema has none";
      EXPECT_TRUE(close(std::stod(m[2]), *k->min)) << key << ": README lower bound " << m[2] << ", schema " << *k->min;
      EXPECT_EQ(m[1] != ">", k->min_inclusive) << key << ": lower bound inclusivity";
    }
  }
  std::printf("%d documented keys checked, %d of them with a range\n", rows, ranges);
  EXPECT_GE(rows, static_cast<int>(landslide::app::sceneKeys().size()) - 5);
}
