#include "pixsrp/sweep/spin.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "pixsrp/tables/table_csv.h"

namespace pixsrp {

SpinAxes spinAxesFor(const Vec3& axis_B) {
  if (!axis_B.allFinite() || axis_B.norm() < 1e-12) throw std::invalid_argument("the spin axis must be a non-zero vector");
  SpinAxes a;
  a.axis_B = axis_B.normalized();
  int least = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(a.axis_B[i]) < std::abs(a.axis_B[least])) least = i;
  const Vec3 e = Vec3::Unit(least);
  a.reference_B = (e - e.dot(a.axis_B) * a.axis_B).normalized();
  a.third_B = a.axis_B.cross(a.reference_B);
  return a;
}

SpinPhase spinPhase(const SpinAxes& axes, double gamma_rad, double psi_rad) {
  // Eq. (8) inverted: x_s = cos(psi) x - sin(psi) y, y_s = sin(psi) x + cos(psi) y.
  const double c = std::cos(psi_rad), s = std::sin(psi_rad);
  SpinPhase p;
  p.xs_B = c * axes.reference_B - s * axes.third_B;
  p.ys_B = s * axes.reference_B + c * axes.third_B;
  p.sun_B = (std::sin(gamma_rad) * p.xs_B + std::cos(gamma_rad) * axes.axis_B).normalized();
  return p;
}

SrpTable runSpinSweep(const SrpModel& model, const SpinSettings& spin, const TraceSettings& settings,
                       const std::function<void(std::size_t done, std::size_t total)>& progress, const RunControl& control) {
  const double steps = 180.0 / spin.gammaStep_deg;
  if (!(spin.gammaStep_deg > 0.0) || std::abs(steps - std::round(steps)) > 1e-9)
    throw std::invalid_argument(fmt::format("the gamma step must divide 180 deg, not {}", spin.gammaStep_deg));
  if (spin.phases < 1) throw std::invalid_argument(fmt::format("at least one spin phase is needed, not {}", spin.phases));
  SrpTable table;
  table.kind = SweepKind::Spin;
  table.spinAxes = spinAxesFor(spin.axis_B);
  table.phases = spin.phases;
  table.step_deg = spin.gammaStep_deg;
  table.metadata = metadataFor(model, settings);
  table.effects = effectsOf(model, settings);
  table.parameters = tableParameters(model, settings);
  const int gammas = static_cast<int>(std::round(steps)) + 1;

  // Every (gamma, phase) direction; along the axis (gamma 0 and 180) every phase sees the same
  // Sun, which is traced once.
  std::vector<std::pair<Vec3, Vec3>> directions;
  std::vector<std::vector<std::size_t>> traceOf(static_cast<std::size_t>(gammas));
  std::vector<std::vector<SpinPhase>> phasesOf(static_cast<std::size_t>(gammas));
  for (int g = 0; g < gammas; ++g) {
    const double gamma_rad = g == gammas - 1 ? std::numbers::pi : g * spin.gammaStep_deg * std::numbers::pi / 180.0;
    const bool alongAxis = g == 0 || g == gammas - 1;
    const Vec3 articulationSun_B = spinPhase(table.spinAxes, gamma_rad, 0.0).sun_B;
    for (int k = 0; k < spin.phases; ++k) {
      const SpinPhase p = spinPhase(table.spinAxes, gamma_rad, 2.0 * std::numbers::pi * k / spin.phases);
      phasesOf[static_cast<std::size_t>(g)].push_back(p);
      if (alongAxis && k > 0) {
        traceOf[static_cast<std::size_t>(g)].push_back(traceOf[static_cast<std::size_t>(g)].front());
        continue;
      }
      traceOf[static_cast<std::size_t>(g)].push_back(directions.size());
      directions.emplace_back(p.sun_B, articulationSun_B);
    }
  }
  const std::vector<DirectionValues> results =
      traceDirections(model, directions, settings, control, fmt::format("spin phases={} gamma_step_deg={}", spin.phases, spin.gammaStep_deg),
                      progress);
  if (!control.isRoot()) return table;

  const double mass_kg = model.spacecraft().mass_kg;
  for (int g = 0; g < gammas; ++g) {
    SweepRow row;
    row.gamma_deg = g == gammas - 1 ? 180.0 : g * spin.gammaStep_deg;
    row.partials.resize(table.parameters.size());
    // The average over the phases in the sun-spin-axis frame, of the values and of each partial.
    const auto add = [&](RowValues& out, const DirectionValues& r, const SpinPhase& p) {
      const auto inSpinFrame = [&](const Vec3& v) { return Vec3(v.dot(p.xs_B), v.dot(p.ys_B), v.dot(table.spinAxes.axis_B)); };
      out.force_N += inSpinFrame(r.force_N);
      out.torque_Nm += inSpinFrame(r.torque_Nm);
      if (table.effects.any()) {
        out.thermal.force_N += inSpinFrame(r.thermalForce_N);
        out.thermal.torque_Nm += inSpinFrame(r.thermalTorque_Nm);
        out.emitters.force_N += inSpinFrame(r.emitterForce_N);
        out.emitters.torque_Nm += inSpinFrame(r.emitterTorque_Nm);
      }
    };
    const auto finish = [&](RowValues& out) {
      out.force_N /= spin.phases;
      out.torque_Nm /= spin.phases;
      out.accel_mps2 = out.force_N / mass_kg;
      for (PartValues* part : {&out.thermal, &out.emitters}) {
        part->force_N /= spin.phases;
        part->torque_Nm /= spin.phases;
        part->accel_mps2 = part->force_N / mass_kg;
      }
    };
    for (int k = 0; k < spin.phases; ++k) {
      const SpinPhase& p = phasesOf[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)];
      const DirectionValues& r = results[traceOf[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)]];
      add(row, r, p);
      for (std::size_t i = 0; i < row.partials.size(); ++i) add(row.partials[i], r.partials[i], p);
    }
    finish(row);
    for (RowValues& d : row.partials) finish(d);
    table.rows.push_back(row);
  }
  return table;
}

}  // namespace pixsrp
