#include <fmt/format.h>

#include "bindings.h"
#include "pixsrp/error.h"
#include "pixsrp/version.h"

namespace pixsrp::py {

nb::object toNumpy(std::vector<double>&& values, std::initializer_list<std::size_t> shape) {
  auto* owned = new std::vector<double>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<double>*>(p); });
  return Array(owned->data(), shape, owner).cast();
}

nb::object toNumpy(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  return toNumpy(std::move(flat), {vectors.size(), 3});
}

nb::object toNumpy(const Vec3& v) { return toNumpy(std::vector<double>{v.x(), v.y(), v.z()}, {3}); }

std::vector<Vec3> vectorsOf(const Vectors& a, const char* what) {
  const bool one = a.ndim() == 1 && a.shape(0) == 3;
  if (!one && !(a.ndim() == 2 && a.shape(1) == 3))
    throw std::invalid_argument(fmt::format("{} must be a 3-vector or an n x 3 array", what));
  const std::size_t n = one ? 1 : a.shape(0);
  std::vector<Vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = Vec3(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
  return out;
}

}  // namespace pixsrp::py

NB_MODULE(_core, m) {
  using namespace pixsrp::py;
  m.doc() = "pixsrp: solar radiation pressure of spacecraft by pixel-array ray tracing (the C++ core)";
  m.attr("__version__") = pixsrp::kVersion;
  nb::exception<pixsrp::InputError>(m, "InputError", PyExc_ValueError);
  bindModel(m);
  bindTables(m);
  bindEval(m);
}
