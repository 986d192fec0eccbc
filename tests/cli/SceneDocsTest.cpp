// Every scene key in the schema is documented in data/scenes/README.md.
#include <gtest/gtest.h>

#include "CommandRunner.hpp"
#include "SceneSchema.hpp"

TEST(SceneDocs, EveryKeyIsDocumented) {
  const std::string doc = landslide::testing::readAll(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/README.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& k : landslide::app::sceneKeys())
    EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos) << k.path << " is not documented";
}
