#include <iostream>
#include <nlohmann/json.hpp>

#include "Commands.hpp"
#include "DemScene.hpp"
#include "Scene.hpp"
#include "landslide/geomech/LimitEquilibrium.hpp"

namespace landslide::app {

int lemCommand(const LemOptions& o) {
  std::optional<Scene> scene;
  try {
    scene = Scene::load(o.scene, o.sets);
    if (isDemScene(*scene))
      throw SceneError({o.scene + ": solver = 'dem' has no slope for limit equilibrium; allowed: solver: sph"});
  } catch (const SceneError& e) {
    printSceneErrors(e.messages());
    return kExitBadInput;
  }
  const SolverSettings s = scene->solverSettings();
  const SoilStrength strength{s.material.density * s.loading.gravity, s.material.cohesion, s.material.friction_angle};
  const CriticalCircle c = findCriticalCircle(s.geometry, strength);
  nlohmann::json j = {{"method", "bishop_simplified"},
                      {"factor_of_safety", c.factor_of_safety},
                      {"circle", {{"xc", c.circle.xc}, {"yc", c.circle.yc}, {"radius", c.circle.radius}}},
                      {"cohesion", strength.cohesion},
                      {"friction_angle", strength.friction_angle},
                      {"unit_weight", strength.unit_weight}};
  if (o.critical_cohesion) j["critical_cohesion"] = criticalCohesionLem(s.geometry, strength, 1.0);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "Bishop's simplified method, circular slip surfaces (c = " << strength.cohesion
              << " Pa, phi = " << strength.friction_angle << " deg, gamma = " << strength.unit_weight << " N/m^3)\n"
              << "  factor of safety: " << c.factor_of_safety << "\n"
              << "  critical circle:  centre (" << c.circle.xc << ", " << c.circle.yc << ") m, radius "
              << c.circle.radius << " m\n";
    if (o.critical_cohesion)
      std::cout << "  critical cohesion (F = 1): " << j["critical_cohesion"].get<double>() << " Pa\n";
  }
  return kExitOk;
}

}  // namespace landslide::app
