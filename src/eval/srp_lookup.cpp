#include "pixsrp/eval/srp_lookup.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "pixsrp/error.h"
#include "pixsrp/eval/spad_file.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/fourier_json.h"
#include "pixsrp/tables/table_csv.h"

namespace pixsrp::eval {
namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

/// The caller's flux: positive, or 0 for the table's own.
void requireFlux(double flux_Wpm2, const std::string& fileName) {
  if (!(flux_Wpm2 >= 0.0) || !std::isfinite(flux_Wpm2)) throw InputError(fileName, 0, fmt::format("the flux must be positive, not {}", flux_Wpm2));
}

/// The factor from a table's forces, traced at `tableFlux_Wpm2`, to those at `flux_Wpm2` (0: as traced).
double fluxScale(double flux_Wpm2, double tableFlux_Wpm2, const std::string& fileName) {
  requireFlux(flux_Wpm2, fileName);
  if (flux_Wpm2 == 0.0) return 1.0;
  if (!(tableFlux_Wpm2 > 0.0) || !std::isfinite(tableFlux_Wpm2))
    throw InputError(fileName, 0, "the table does not say the flux it was traced at (flux_Wpm2), so it cannot be scaled to another");
  return flux_Wpm2 / tableFlux_Wpm2;
}

}  // namespace

SrpLookup SrpLookup::load(const std::string& path, double flux_Wpm2) {
  const std::string text = readFile(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return fromFourierJson(text, path, flux_Wpm2);
  if (text.find("Analysis Type") != std::string::npos && text.find("Motion") != std::string::npos) return fromSpad(text, path, flux_Wpm2);
  SrpTable table = readTableCsv(text, path);
  const std::string partials = partialsPathFor(path);
  if (std::filesystem::is_regular_file(partials)) readPartialsCsv(readFile(partials), partials, table);
  return fromTable(table, path, flux_Wpm2);
}

SrpLookup SrpLookup::fromCsv(const std::string& text, const std::string& fileName, double flux_Wpm2) {
  return fromTable(readTableCsv(text, fileName), fileName, flux_Wpm2);
}

SrpLookup SrpLookup::fromSpad(const std::string& text, const std::string& fileName, double flux_Wpm2) {
  requireFlux(flux_Wpm2, fileName);
  // The area vectors become forces at the flux asked for, so that the table needs no scaling.
  return fromTable(spadTable(parseSpad(text, fileName), flux_Wpm2 > 0.0 ? flux_Wpm2 : kDefaultFlux_Wpm2), fileName, 0.0);
}

SrpLookup SrpLookup::fromTable(const SrpTable& t, const std::string& fileName, double flux_Wpm2) {
  SrpLookup l;
  l.source_ = fileName;
  l.mass_kg_ = t.metadata.mass_kg;
  l.hasTorque_ = t.hasTorque;
  l.effects_ = t.effects;
  const double scale = fluxScale(flux_Wpm2, t.metadata.flux_Wpm2, fileName);
  l.flux_Wpm2_ = flux_Wpm2 > 0.0 ? flux_Wpm2 : t.metadata.flux_Wpm2;
  l.parameters_ = t.parameters;
  const auto addPartials = [&](const SweepRow& r) {
    if (r.partials.size() != l.parameters_.size())
      throw InputError(fileName, 0, fmt::format("a row has {} partials, the table names {} parameters", r.partials.size(), l.parameters_.size()));
    for (const RowValues& d : r.partials) l.partialNodes_.push_back({scale * d.force_N, scale * d.torque_Nm});
  };
  if (t.kind == SweepKind::LatLonGrid) {
    l.kind_ = Kind::LatLonGrid;
    l.latStep_deg_ = t.step_deg;
    l.lonStep_deg_ = t.lonStep();
    const double latCells = t.step_deg > 0.0 ? 180.0 / l.latStep_deg_ : 0.0, lonCells = l.lonStep_deg_ > 0.0 ? 360.0 / l.lonStep_deg_ : 0.0;
    l.nLat_ = static_cast<int>(std::lround(std::min(latCells, 1e6)));
    l.nLon_ = static_cast<int>(std::lround(std::min(lonCells, 2e6)));
    const std::size_t nodes = static_cast<std::size_t>(l.nLon_ + 1) * static_cast<std::size_t>(l.nLat_ + 1);
    if (l.nLat_ < 1 || l.nLon_ < 1 || std::abs(latCells - l.nLat_) > 1e-9 || std::abs(lonCells - l.nLon_) > 1e-9 || t.rows.size() != nodes)
      throw InputError(fileName, 0, fmt::format("a grid of step {} deg must have {} rows, not {}", t.step_deg, nodes, t.rows.size()));
    for (std::size_t k = 0; k < nodes; ++k) {
      const SweepDirection& d = t.rows[k].direction;
      const int i = static_cast<int>(k) / (l.nLat_ + 1), j = static_cast<int>(k) % (l.nLat_ + 1);
      if (std::abs(d.lon_deg - (-180.0 + i * l.lonStep_deg_)) > 1e-9 || std::abs(d.lat_deg - (-90.0 + j * l.latStep_deg_)) > 1e-9)
        throw InputError(fileName, 0,
                         fmt::format("row {} is at lat {} lon {}: a grid runs lon-major from -180 with lat ascending from -90", k + 1,
                                     d.lat_deg, d.lon_deg));
      l.nodes_.push_back(nodeOf(t.rows[k], scale));
      addPartials(t.rows[k]);
    }
  } else if (t.kind == SweepKind::Eps) {
    l.kind_ = Kind::Eps;
    // Interpolation needs a pair of rows: one row alone left the stencil's lower row at -1.
    if (t.rows.size() < 2) throw InputError(fileName, 0, fmt::format("an eps table needs at least two rows, not {}", t.rows.size()));
    for (const SweepRow& r : t.rows) {
      if (!l.eps_deg_.empty() && !(r.direction.eps_deg > l.eps_deg_.back()))
        throw InputError(fileName, 0, "the EPS angles of an eps table must increase down the table");
      l.eps_deg_.push_back(r.direction.eps_deg);
      l.nodes_.push_back(nodeOf(r, scale));
      addPartials(r);
    }
  } else {
    throw InputError(fileName, 0, fmt::format("a '{}' table cannot be interpolated: use a grid or an eps table", tableKindName(t.kind)));
  }
  return l;
}

SrpLookup SrpLookup::fromFourierJson(const std::string& text, const std::string& fileName, double flux_Wpm2) {
  const FourierModel f = readFourierJson(text, fileName);
  SrpLookup l;
  l.source_ = fileName;
  l.kind_ = Kind::Fourier;
  l.mass_kg_ = f.metadata.mass_kg;
  const double scale = fluxScale(flux_Wpm2, f.metadata.flux_Wpm2, fileName);
  l.flux_Wpm2_ = flux_Wpm2 > 0.0 ? flux_Wpm2 : f.metadata.flux_Wpm2;
  l.fourier_ = f;
  l.fourier_.a0 *= scale;
  for (int k = 0; k < f.order; ++k) l.fourier_.a[k] *= scale, l.fourier_.b[k] *= scale;
  return l;
}

SrpLookup::Node SrpLookup::nodeOf(const RowValues& r, double scale) {
  return {scale * r.force_N,          scale * r.torque_Nm,          scale * r.thermal.force_N,
          scale * r.thermal.torque_Nm, scale * r.emitters.force_N, scale * r.emitters.torque_Nm};
}

namespace {

/// sum_k w[k] x nodes[k], channel by channel: the first `channels` (2, the total's force and
/// torque, for a table without parts; 6 with them); the rest are zero.
template <std::size_t N>
std::array<Vec3, 6> blend(const std::array<double, N>& w, const std::array<const std::array<Vec3, 6>*, N>& nodes, std::size_t channels) {
  std::array<Vec3, 6> out;
  for (Vec3& v : out) v.setZero();
  for (std::size_t c = 0; c < channels; ++c) {
    out[c] = w[0] * (*nodes[0])[c];
    for (std::size_t k = 1; k < N; ++k) out[c] += w[k] * (*nodes[k])[c];
  }
  return out;
}

}  // namespace

double SrpLookup::massFor(double mass_kg) const {
  if (!(mass_kg >= 0.0) || !std::isfinite(mass_kg)) throw InputError(source_, 0, fmt::format("the mass must be positive, not {}", mass_kg));
  const double mass = mass_kg > 0.0 ? mass_kg : mass_kg_;
  if (!(mass > 0.0)) throw InputError(source_, 0, "the table holds no mass: give one (--mass)");
  return mass;
}

SrpValue SrpLookup::finish(const Node& values, bool hasTorque, double distance_m, double mass_kg) const {
  const double mass = massFor(mass_kg);
  if (!(distance_m > 0.0) || !std::isfinite(distance_m))
    throw InputError(source_, 0, fmt::format("the Sun distance must be positive and finite, not {} m", distance_m));
  const double scale = (kAstronomicalUnit_m / distance_m) * (kAstronomicalUnit_m / distance_m);
  SrpValue v;
  v.force_N = scale * values[0];
  v.torque_Nm = scale * values[1];
  v.accel_mps2 = v.force_N / mass;
  v.hasTorque = hasTorque;
  v.hasThermal = effects_.thermal;
  v.hasEmitters = effects_.emitters;
  if (effects_.any()) {
    v.thermal = {scale * values[2] / mass, scale * values[2], scale * values[3]};
    v.emitters = {scale * values[4] / mass, scale * values[4], scale * values[5]};
  }
  return v;
}

namespace {

/// The latitude and longitude [deg] of a Sun vector, refused when it has no direction.
std::pair<double, double> latLonOf(const Vec3& sun_B, const std::string& source) {
  // Scaled by its largest component first, so that a vector too long or too short for its norm
  // to be a double still has a direction.
  const double largest = sun_B.cwiseAbs().maxCoeff();
  if (!std::isfinite(largest) || !(largest > 0.0))
    throw InputError(source, 0, fmt::format("the Sun vector must be finite and not zero, not [{}, {}, {}]", sun_B.x(), sun_B.y(), sun_B.z()));
  const Vec3 s = (sun_B / largest).normalized();
  return {std::asin(std::clamp(s.z(), -1.0, 1.0)) / kDeg, std::atan2(s.y(), s.x()) / kDeg};
}

}  // namespace

SrpPartials SrpLookup::partialsStorage() const {
  const auto n = static_cast<Eigen::Index>(parameters_.size());
  return {Eigen::Matrix3Xd::Zero(3, n), Eigen::Matrix3Xd::Zero(3, n), Eigen::Matrix3Xd::Zero(3, n)};
}

SrpValue SrpLookup::atSun(const Vec3& sun_B, double distance_m, double mass_kg) const {
  const auto [lat, lon] = latLonOf(sun_B, source_);
  return atLatLon(lat, lon, distance_m, mass_kg);
}

SrpValue SrpLookup::atSun(const Vec3& sun_B, double distance_m, double mass_kg, SrpPartials& partials) const {
  const auto [lat, lon] = latLonOf(sun_B, source_);
  return atLatLon(lat, lon, distance_m, mass_kg, partials);
}

SrpValue SrpLookup::atLatLon(double lat_deg, double lon_deg, double distance_m, double mass_kg) const {
  return valueAt(gridStencil(lat_deg, lon_deg), distance_m, mass_kg, nullptr);
}

SrpValue SrpLookup::atLatLon(double lat_deg, double lon_deg, double distance_m, double mass_kg, SrpPartials& partials) const {
  return valueAt(gridStencil(lat_deg, lon_deg), distance_m, mass_kg, &partials);
}

SrpValue SrpLookup::atEps(double eps_deg, double distance_m, double mass_kg, SrpPartials& partials) const {
  if (kind_ == Kind::Fourier) throw InputError(source_, 0, "a Fourier model has no partials: evaluate the eps table they were written with");
  return valueAt(epsStencil(eps_deg), distance_m, mass_kg, &partials);
}

SrpValue SrpLookup::valueAt(const Stencil& s, double distance_m, double mass_kg, SrpPartials* partials) const {
  const std::size_t channels = effects_.any() ? 6 : 2;
  const SrpValue v = s.count == 4 ? finish(blend<4>({s.weight[0], s.weight[1], s.weight[2], s.weight[3]},
                                                    {&nodes_[s.node[0]], &nodes_[s.node[1]], &nodes_[s.node[2]], &nodes_[s.node[3]]}, channels),
                                           hasTorque_, distance_m, mass_kg)
                                  : finish(blend<2>({s.weight[0], s.weight[1]}, {&nodes_[s.node[0]], &nodes_[s.node[1]]}, channels), true,
                                           distance_m, mass_kg);
  if (!partials) return v;
  const std::size_t n = parameters_.size();
  if (n == 0) throw InputError(source_, 0, "the table has no partials (no TABLE.partials.csv beside it; trace with --partials)");
  for (const Eigen::Matrix3Xd* m : {&partials->accel_mps2, &partials->force_N, &partials->torque_Nm})
    if (m->cols() != static_cast<Eigen::Index>(n))
      throw InputError(source_, 0, fmt::format("the partials' storage has {} columns, the table {} parameters (use partialsStorage)", m->cols(), n));
  // The same weights in the same order as the value, then the same distance and mass scaling.
  const double scale = (kAstronomicalUnit_m / distance_m) * (kAstronomicalUnit_m / distance_m), mass = massFor(mass_kg);
  for (std::size_t i = 0; i < n; ++i) {
    Vec3 f = s.weight[0] * partialNodes_[s.node[0] * n + i][0], t = s.weight[0] * partialNodes_[s.node[0] * n + i][1];
    for (int k = 1; k < s.count; ++k) {
      const auto& node = partialNodes_[s.node[static_cast<std::size_t>(k)] * n + i];
      f += s.weight[static_cast<std::size_t>(k)] * node[0];
      t += s.weight[static_cast<std::size_t>(k)] * node[1];
    }
    const auto col = static_cast<Eigen::Index>(i);
    partials->force_N.col(col) = scale * f;
    partials->torque_Nm.col(col) = scale * t;
    partials->accel_mps2.col(col) = scale * f / mass;
  }
  return v;
}

SrpLookup::Stencil SrpLookup::gridStencil(double lat_deg, double lon_deg) const {
  if (kind_ != Kind::LatLonGrid) throw InputError(source_, 0, "an EPS table or Fourier model is evaluated at an EPS angle (--eps)");
  if (!(std::abs(lat_deg) <= 90.0)) throw InputError(source_, 0, fmt::format("the latitude must lie in [-90, 90] deg, not {}", lat_deg));
  if (!std::isfinite(lon_deg)) throw InputError(source_, 0, fmt::format("the longitude must be finite, not {}", lon_deg));
  if (std::abs(lon_deg) > 180.0) lon_deg = std::remainder(lon_deg, 360.0);
  // Cell (i, j) and the fractions (fu, fv) within it; the last node row and column are reached
  // with a fraction of exactly 1, so the wrap at lon = +-180 and the poles need no special case:
  // the table holds both lon = -180 and 180, and a pole row holds one value.
  const double u = std::clamp((lon_deg + 180.0) / lonStep_deg_, 0.0, static_cast<double>(nLon_));
  const double v = std::clamp((lat_deg + 90.0) / latStep_deg_, 0.0, static_cast<double>(nLat_));
  const int i = std::min(static_cast<int>(u), nLon_ - 1), j = std::min(static_cast<int>(v), nLat_ - 1);
  const double fu = u - i, fv = v - j;
  const auto node = [this](int ii, int jj) { return static_cast<std::size_t>(ii) * static_cast<std::size_t>(nLat_ + 1) + static_cast<std::size_t>(jj); };
  const double w00 = (1 - fu) * (1 - fv), w10 = fu * (1 - fv), w01 = (1 - fu) * fv, w11 = fu * fv;
  return {{node(i, j), node(i + 1, j), node(i, j + 1), node(i + 1, j + 1)}, {w00, w10, w01, w11}, 4};
}

SrpValue SrpLookup::atEps(double eps_deg, double distance_m, double mass_kg) const {
  if (kind_ == Kind::Fourier) {
    if (!std::isfinite(eps_deg)) throw InputError(source_, 0, fmt::format("the EPS angle must be finite, not {}", eps_deg));
    if (!(mass_kg_ > 0.0)) throw InputError(source_, 0, "the Fourier model holds no mass in its metadata");
    return finish({fourier_(eps_deg * kDeg) * mass_kg_, Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, false, distance_m,
                  mass_kg);
  }
  return valueAt(epsStencil(eps_deg), distance_m, mass_kg, nullptr);
}

SrpLookup::Stencil SrpLookup::epsStencil(double eps_deg) const {
  if (kind_ == Kind::LatLonGrid) throw InputError(source_, 0, "a lat/lon grid is evaluated for a Sun direction (--sun)");
  if (!std::isfinite(eps_deg)) throw InputError(source_, 0, fmt::format("the EPS angle must be finite, not {}", eps_deg));
  if (eps_deg < eps_deg_.front() || eps_deg > eps_deg_.back())
    throw InputError(source_, 0, fmt::format("EPS {} deg is outside the table's {} .. {} deg", eps_deg, eps_deg_.front(), eps_deg_.back()));
  const auto it = std::upper_bound(eps_deg_.begin(), eps_deg_.end(), eps_deg);
  const std::size_t hi = std::min<std::size_t>(static_cast<std::size_t>(it - eps_deg_.begin()), eps_deg_.size() - 1), lo = hi - 1;
  const double f = (eps_deg - eps_deg_[lo]) / (eps_deg_[hi] - eps_deg_[lo]);
  return {{lo, hi, 0, 0}, {1 - f, f, 0, 0}, 2};
}

}  // namespace pixsrp::eval
