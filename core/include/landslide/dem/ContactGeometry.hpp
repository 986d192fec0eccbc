#pragma once
// Narrow phase: where two bodies touch, along which normal, and how deep.
//
// Super-quadric pairs use the common-normal condition written through support functions: for a unit
// normal n, A's deepest point towards B is X_A = c_A + s_A(n) and B's towards A is X_B = c_B + s_B(-n);
// both already have normals +-n. The contact is the n minimising
//     f(n) = h_A(n) + h_B(-n) - n.(c_B - c_A)
// (the overlap of the two bodies' projections on n). By the separating-axis theorem for convex
// bodies, min f < 0 means separated and any n with f(n) < 0 proves it, so a contact can never be
// missed; at the minimum X_A - X_B = f n, the overlap is f, and the contact point is the midpoint.
// The minimisation is a safeguarded Newton iteration on the sphere (2 unknowns), warm-started from
// the previous step's normal.
#include <Eigen/Geometry>
#include <optional>

#include "landslide/Types.hpp"
#include "landslide/dem/SuperQuadric.hpp"

namespace landslide::dem {

struct BodyPose {
  const SuperQuadric* shape;
  Vec3 centre;
  Mat3 rotation;  // body -> world
};

struct ContactGeometry {
  double overlap = 0.0;    // > 0 when touching (m)
  Vec3 normal;             // unit, from the first body towards the second (or the wall)
  Vec3 point;              // contact point (midway between the two deepest points)
  int iterations = 0;      // Newton iterations used (diagnostics)
};

// World-frame support offset of a posed body in direction n.
Vec3 supportWorld(const BodyPose& b, const Vec3& n);

// Oriented-bounding-box overlap (separating-axis test over 15 axes) of the bodies' boxes +-semi-axes.
bool orientedBoxesOverlap(const BodyPose& a, const BodyPose& b);

// Contact of two spheres of radii ra and rb (cb already the periodic image nearest to ca): the closed
// form, which bodyContact takes for two spheres and the DEM's pair loop calls directly (inline there).
[[gnu::always_inline]] inline std::optional<ContactGeometry> sphereContact(const Vec3& ca, double ra, const Vec3& cb,
                                                                           double rb) {
  const Vec3 d = cb - ca;
  const double dist = d.norm();
  const double overlap = ra + rb - dist;
  if (overlap <= 0.0 || dist <= 0.0) return std::nullopt;
  ContactGeometry c;
  c.overlap = overlap;
  c.normal = d / dist;
  c.point = ca + (ra - 0.5 * overlap) * c.normal;
  return c;
}

// Contact of two posed bodies (b.centre already the periodic image nearest to a). `warm_normal`, if
// given and non-zero, seeds the iteration.
std::optional<ContactGeometry> bodyContact(const BodyPose& a, const BodyPose& b, const Vec3* warm_normal = nullptr);

// Contact with the half-space {x : (x - p0).n_wall >= 0} (n_wall unit, pointing into the domain).
std::optional<ContactGeometry> planeContact(const BodyPose& a, const Vec3& p0, const Vec3& n_wall);

struct Triangle {
  Vec3 v0, v1, v2;
  Vec3 normal = Vec3::Zero();  // unit
};
struct TriangleContact {
  ContactGeometry geometry;
  bool face = false;  // the deepest point projects inside the triangle (else an edge or vertex contact)
};
// Contact with a two-sided triangle: a face contact when the body's deepest point towards the
// triangle's plane projects inside it; otherwise an edge/vertex contact through the triangle point
// closest to the body's centre (exact for spheres, the tangent-plane approximation for super-quadrics).
std::optional<TriangleContact> triangleContact(const BodyPose& a, const Triangle& t);
// Closest point of a triangle to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestPointOnTriangle(const Vec3& p, const Triangle& t);

}  // namespace landslide::dem
