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

// The same with chunks handed out as threads come free, for loops whose iterations differ in cost
// (contacts: a touching pair costs many times a rejected one). Only for bodies that write nothing but
// their own index's results: the results then do not depend on which thread ran what.
template <class Body>
void parallelForBalanced(std::size_t begin, std::size_t end, Body&& body) {
  const long long b = static_cast<long long>(begin), e = static_cast<long long>(end);
#pragma omp parallel for schedule(dynamic, 64)
  for (long long i = b; i < e; ++i) body(static_cast<std::size_t>(i));
}

}  // namespace landslide
