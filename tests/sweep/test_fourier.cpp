// The least-squares Fourier fit in the EPS angle (see docs/tables.md), its JSON file, and its evaluation.
#include <sstream>

#include "pixsrp/error.h"
#include "pixsrp/eval/srp_lookup.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/sweep/fourier.h"
#include "test_util.h"

namespace pixsrp::test {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// A known series of order 3 in every axis (m/s^2).
FourierModel knownSeries() {
  FourierModel m;
  m.order = 3;
  m.a0 = Vec3(1e-8, -2e-9, 3e-8);
  m.a = {Vec3(-4e-8, 1e-9, 2e-8), Vec3(5e-9, 0.0, -6e-9), Vec3(1e-9, 2e-10, 3e-9)};
  m.b = {Vec3(7e-8, -3e-9, 1e-9), Vec3(-2e-9, 1e-10, 4e-9), Vec3(6e-10, 0.0, -5e-10)};
  return m;
}

TEST(Fourier, FitRecoversAKnownSeries) {
  const FourierModel truth = knownSeries();
  std::vector<double> eps;
  std::vector<Vec3> accel;
  for (int d = 0; d <= 180; d += 5) eps.push_back(d * kDegToRad), accel.push_back(truth(d * kDegToRad));
  for (int order : {3, 5}) {
    const FourierModel fit = fitFourier(eps, accel, order);
    EXPECT_LT((fit.a0 - truth.a0).norm(), 1e-20) << order;
    for (int k = 0; k < order; ++k) {
      const Vec3 a = k < 3 ? truth.a[k] : Vec3::Zero(), b = k < 3 ? truth.b[k] : Vec3::Zero();
      EXPECT_LT((fit.a[k] - a).norm(), 1e-19) << order << " a" << k + 1;
      EXPECT_LT((fit.b[k] - b).norm(), 1e-19) << order << " b" << k + 1;
    }
    EXPECT_LT(fit.rms_mps2.maxCoeff(), 1e-21);
    EXPECT_LT(fit.maxResidual_mps2.maxCoeff(), 1e-21);
  }
  EXPECT_THROW(fitFourier(std::vector<double>(5, 0.0), std::vector<Vec3>(5, Vec3::Zero()), 2), std::invalid_argument);  // repeated angles
  EXPECT_THROW(fitFourier({0.0, 1.0, 2.0}, {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}, 2), std::invalid_argument);  // too few
}

TEST(Fourier, LowerOrderReportsItsResiduals) {
  const FourierModel truth = knownSeries();
  std::vector<double> eps;
  std::vector<Vec3> accel;
  for (int d = 0; d <= 180; d += 2) eps.push_back(d * kDegToRad), accel.push_back(truth(d * kDegToRad));
  const FourierModel fit = fitFourier(eps, accel, 1);
  EXPECT_GT(fit.rms_mps2.x(), 1e-10);
  EXPECT_GE(fit.maxResidual_mps2.x(), fit.rms_mps2.x());
  double worst = 0.0;
  for (std::size_t i = 0; i < eps.size(); ++i) worst = std::max(worst, std::abs(fit(eps[i]).x() - accel[i].x()));
  EXPECT_DOUBLE_EQ(worst, fit.maxResidual_mps2.x());
}

TEST(Fourier, JsonRoundTripAndEvaluation) {
  FourierModel m = knownSeries();
  m.metadata.mass_kg = 1500.0;
  std::ostringstream json;
  writeFourierJson(json, m);
  const FourierModel f = readFourierJson(json.str(), "m.json");
  EXPECT_EQ(f.order, 3);
  EXPECT_EQ(f.a0, m.a0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(f.a[k], m.a[k]);
    EXPECT_EQ(f.b[k], m.b[k]);
  }
  EXPECT_EQ(f.metadata.mass_kg, 1500.0);
  EXPECT_EQ(f.rms_mps2, m.rms_mps2);
  EXPECT_EQ(f.points, m.points);
  const eval::SrpLookup lookup = eval::SrpLookup::fromFourierJson(json.str(), "m.json");
  for (double eps : {0.0, 37.0, 90.0, 180.0}) {
    const eval::SrpValue v = lookup.atEps(eps);
    EXPECT_LT((v.accel_mps2 - m(eps * kDegToRad)).norm(), 1e-22);
    EXPECT_LT((v.force_N - 1500.0 * m(eps * kDegToRad)).norm(), 1e-18);
    EXPECT_FALSE(v.hasTorque);
    EXPECT_LT((lookup.atEps(eps, 2.0 * kAstronomicalUnit_m, 750.0).accel_mps2 - 0.5 * m(eps * kDegToRad)).norm(), 1e-22);
  }
  EXPECT_THROW(readFourierJson("{\"format\": \"other\"}", "m.json"), InputError);
  EXPECT_THROW(readFourierJson("not json", "m.json"), InputError);
}

}  // namespace
}  // namespace pixsrp::test
