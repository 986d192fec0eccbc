#pragma once
// What a run makes of a scene text before it starts: the parsed scene, its SPH solver settings and, for
// a DEM scene, the translation into solver settings, contact laws and a grain shape. Shared by the
// scene fuzz in ctest and its long version in bench/. Throws SceneError as Scene::parse does.
#include <string>

#include "DemScene.hpp"
#include "Scene.hpp"
#include "landslide/dem/ContactModel.hpp"

namespace landslide::testing {

inline app::Scene resolveScene(const std::string& text, const std::string& origin) {
  app::Scene scene = app::Scene::parse(text, origin, {});
  (void)scene.solverSettings();
  if (app::isDemScene(scene)) {
    const auto d = app::demSetupSettingsFrom(scene, origin);
    const dem::ContactModel model(d.settings.normal_law, d.settings.tangential_law, d.settings.rolling_law,
                                  d.settings.contact);
    (void)d.particles.shapeOf(d.particles.diameter);
  }
  return scene;
}

}  // namespace landslide::testing
