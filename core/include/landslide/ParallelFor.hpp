#pragma once
// The parallel executor of per-particle steps (SPHinXsys style): each step is a loop body
// over particle indices, run by OpenMP with a static schedule so results do not depend on timing.
#include <cstddef>

namespace landslide {

template <class Body>
void parallelFor(std::size_t begin, std::size_t end, Body&& body) {
  const long long b = static_cast<long long>(begin), e = static_cast<long long>(end);
#pragma omp parallel for schedule(static)
  for (long long i = b; i < e; ++i) body(static_cast<std::size_t>(i));
}

}  // namespace landslide
