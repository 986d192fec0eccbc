// The long scene-parser fuzz (the short one runs in ctest): N mutated scenes through Scene::parse.
// Reports tried / rejected / accepted / crashed and the parse rate.
// Usage: bench_scene_fuzz [N] [SEED] [SCENE]   (SCENE from data/scenes, default zienkiewicz_slope.yaml;
// DEM scenes are also translated into solver settings and contact laws)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../tests/support/ResolveScene.hpp"
#include "../tests/support/SceneMutator.hpp"
#include "Scene.hpp"

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 100000;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atol(argv[2])) : 1u;
  const std::string scene_file = argc > 3 ? argv[3] : "zienkiewicz_slope.yaml";
  std::ifstream in(std::string(LANDSLIDE_SOURCE_DIR) + "/data/scenes/" + scene_file);
  if (!in) {
    std::fprintf(stderr, "cannot read data/scenes/%s\n", scene_file.c_str());
    return 2;
  }
  std::stringstream base;
  base << in.rdbuf();
  landslide::testing::SceneMutator mutator(seed);
  long rejected = 0, accepted = 0, crashed = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    const std::string text = mutator.mutate(base.str());
    try {
      (void)landslide::testing::resolveScene(text, "fuzz.yaml");
      ++accepted;
    } catch (const landslide::app::SceneError&) {
      ++rejected;
    } catch (const std::exception& e) {
      ++crashed;
      std::printf("scene %ld: %s\n", i, e.what());
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%ld tried, %ld rejected, %ld accepted, %ld crashed in %.1f s (%.0f scenes/s)\n", n, rejected, accepted,
              crashed, s, n / s);
  return crashed == 0 ? 0 : 1;
}
