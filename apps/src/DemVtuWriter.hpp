#pragma once
// DEM snapshots as VTK XML unstructured grids: one vertex per particle with position, orientation
// (quaternion w, x, y, z), semi-axes, blockiness, velocity, angular velocity, and glyph-ready arrays:
// `shape_tensor` = R diag(2a, 2b, 2c) R^T (ParaView's Tensor Glyph with a sphere source draws each
// particle's ellipsoid) and `equivalent_diameter` for a sphere glyph. writeDemShapesVtu tessellates
// every particle's true super-quadric surface instead.
#include <filesystem>

#include "VtuWriter.hpp"
#include "landslide/dem/DemParticles.hpp"

namespace landslide::app {

// slice_thickness and grain_size (m), where given, go into the field data as "slice_thickness_m" and
// "grain_size_m", what the deposit-front filter needs to re-measure the front in ParaView.
void writeDemParticlesVtu(const dem::DemParticles& p, const std::filesystem::path& path, double time_s,
                          VtuEncoding encoding, double slice_thickness = 0.0, double grain_size = 0.0);
// `resolution` parametric steps in latitude (twice as many in longitude) per particle.
void writeDemShapesVtu(const dem::DemParticles& p, const std::filesystem::path& path, double time_s,
                       VtuEncoding encoding, int resolution = 8);

}  // namespace landslide::app
