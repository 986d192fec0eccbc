#include <iostream>

#include "Commands.hpp"
#include "Scene.hpp"

namespace landslide::app {

void printSceneErrors(const std::vector<std::string>& messages) {
  for (const auto& m : messages) std::cerr << "error: " << m << '\n';
  std::cerr << "landslide: the scene is invalid (" << messages.size() << " problem"
            << (messages.size() == 1 ? "" : "s") << "); nothing was written\n";
}

int checkCommand(const std::string& scene_path, const std::vector<std::string>& sets) {
  try {
    const Scene scene = Scene::load(scene_path, sets);
    std::cout << scene.toYaml();
    return kExitOk;
  } catch (const SceneError& e) {
    printSceneErrors(e.messages());
    return kExitBadInput;
  }
}

}  // namespace landslide::app
