#pragma once
// DEM walls: infinite planes and triangle meshes. A wall can be switched off (a gate being lifted).
#include <string>

#include "landslide/Types.hpp"
#include "landslide/dem/TriangleMesh.hpp"

namespace landslide::dem {

struct PlaneWall {
  std::string name;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();  // unit, pointing into the domain
  bool active = true;
};

struct MeshWall {
  std::string name;
  TriangleMesh mesh;
  bool active = true;
  // A rigidly translating mesh (a gate being lifted): its triangles stand at mesh + offset and move
  // at `velocity`, which the contact law sees as the wall's motion.
  Vec3 offset = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
};

}  // namespace landslide::dem
