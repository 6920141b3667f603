#pragma once
// pixsrp._core: the library under Python (nanobind). The pure-Python package python/pixsrp gives
// it its keyword interface; this layer converts, releases the GIL while tracing, and maps errors:
// pixsrp::InputError -> pixsrp.InputError (a ValueError), a sweep stopped by Ctrl-C ->
// KeyboardInterrupt.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <cstddef>
#include <type_traits>
#include <vector>

#include "pixsrp/vec.h"

namespace pixsrp::py {

namespace nb = nanobind;

using Array = nb::ndarray<nb::numpy, double>;
/// Read-only input: n x 3 (or 3) doubles, C-contiguous (the Python layer converts).
using Vectors = nb::ndarray<const double, nb::c_contig, nb::device::cpu>;

/// `values` as a numpy array of `shape`, which takes them over. Returned as a Python object, so
/// that properties (whose policy would be reference_internal) hand it over as it is.
nb::object toNumpy(std::vector<double>&& values, std::initializer_list<std::size_t> shape);
/// n x 3 array of `vectors`.
nb::object toNumpy(const std::vector<Vec3>& vectors);
nb::object toNumpy(const Vec3& v);
/// n x 3 array of `value(item)` for each of `items`.
template <class Items, class F>
nb::object vectorColumn(const Items& items, F&& value) {
  std::vector<Vec3> v;
  v.reserve(items.size());
  for (const auto& item : items) v.push_back(value(item));
  return toNumpy(v);
}

/// Array of `value(item)` for each of `items`, of the type `value` returns.
template <class Items, class F>
nb::object scalarColumn(const Items& items, F&& value) {
  using T = std::decay_t<decltype(value(*items.begin()))>;
  auto* owned = new std::vector<T>();
  owned->reserve(items.size());
  for (const auto& item : items) owned->push_back(value(item));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::ndarray<nb::numpy, T>(owned->data(), {owned->size()}, owner).cast();
}

/// The rows of an n x 3 (or a 3-element) array.
std::vector<Vec3> vectorsOf(const Vectors& a, const char* what);

void bindModel(nb::module_& m);
void bindTables(nb::module_& m);
void bindEval(nb::module_& m);

}  // namespace pixsrp::py
