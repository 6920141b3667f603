// The checkpoint file: exact round trip, a torn or damaged end left out and cut off, a
// checkpoint of another run refused.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "pixsrp/sweep/checkpoint.h"
#include "pixsrp/error.h"

namespace pixsrp::test {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("pixsrp_ckpt_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const char* name) const { return (path / name).string(); }
};

const RunIdentity kIdentity{{"sweep", "latlon_grid step_deg=30"}, {"pitch_m", "0.05"}, {"directions", "5"}};

DirectionValues valuesFor(std::size_t i) {
  DirectionValues v;
  v.force_N = Vec3(1e-6 * static_cast<double>(i) + 1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min());
  v.accel_mps2 = Vec3(std::nextafter(1.0, 2.0), -1e300, 1e-300 * static_cast<double>(i + 1));
  v.torque_Nm = Vec3(M_PI, -M_E, static_cast<double>(i));
  return v;
}

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0; }

void expectSaved(const Checkpoint& c, std::size_t i) {
  ASSERT_TRUE(c.saved()[i].has_value()) << "direction " << i;
  const DirectionValues want = valuesFor(i), got = *c.saved()[i];
  EXPECT_TRUE(sameBits(got.force_N, want.force_N));
  EXPECT_TRUE(sameBits(got.accel_mps2, want.accel_mps2));
  EXPECT_TRUE(sameBits(got.torque_Nm, want.torque_Nm));
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Checkpoint, ValuesComeBackBitForBit) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  {
    Checkpoint c = Checkpoint::create(path, kIdentity);
    for (std::size_t i : {3u, 0u, 4u}) c.append(i, valuesFor(i));
  }
  const Checkpoint c = Checkpoint::resume(path, kIdentity, 5);
  EXPECT_EQ(c.savedCount(), 3u);
  EXPECT_EQ(c.discardedLines(), 0u);
  for (std::size_t i : {0u, 3u, 4u}) expectSaved(c, i);
  EXPECT_FALSE(c.saved()[1].has_value());
  EXPECT_FALSE(c.saved()[2].has_value());
}

TEST(Checkpoint, ATornLastLineIsLeftOutAndCutOff) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  {
    Checkpoint c = Checkpoint::create(path, kIdentity);
    c.append(0, valuesFor(0));
    c.append(1, valuesFor(1));
  }
  const std::string whole = readAll(path);
  // A record cut anywhere: every prefix of the last line is what a kill mid-write could leave.
  const std::size_t lastStart = whole.rfind('\n', whole.size() - 2) + 1;
  for (std::size_t cut = lastStart + 1; cut < whole.size(); cut += 7) {
    { std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, cut); }
    Checkpoint c = Checkpoint::resume(path, kIdentity, 5);
    EXPECT_EQ(c.savedCount(), 1u) << "cut at " << cut;
    EXPECT_EQ(c.discardedLines(), 1u);
    expectSaved(c, 0);
    EXPECT_EQ(fs::file_size(path), lastStart) << "the torn end is cut before appending";
    c.append(2, valuesFor(2));
  }
  const Checkpoint c = Checkpoint::resume(path, kIdentity, 5);
  EXPECT_EQ(c.discardedLines(), 0u);
  EXPECT_EQ(c.savedCount(), 2u);
  expectSaved(c, 2);
}

TEST(Checkpoint, ADamagedRecordAndWhatFollowsAreLeftOut) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  {
    Checkpoint c = Checkpoint::create(path, kIdentity);
    for (std::size_t i = 0; i < 4; ++i) c.append(i, valuesFor(i));
  }
  std::string text = readAll(path);
  const std::size_t third = text.find("\n2 ") + 3;
  text[third] = text[third] == '0' ? '1' : '0';  // one flipped digit: its CRC no longer matches
  { std::ofstream(path, std::ios::binary | std::ios::trunc) << text; }
  const Checkpoint c = Checkpoint::resume(path, kIdentity, 5);
  EXPECT_EQ(c.savedCount(), 2u);
  EXPECT_EQ(c.discardedLines(), 2u);
}

TEST(Checkpoint, AnotherRunsCheckpointIsRefusedNamingTheField) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  { Checkpoint::create(path, kIdentity); }
  RunIdentity other = kIdentity;
  other[1].second = "0.02";
  try {
    Checkpoint::resume(path, other, 5);
    FAIL() << "resumed another run's checkpoint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pitch_m is '0.05', this run's is '0.02'"), std::string::npos) << e.what();
  }
  other = kIdentity;
  other.emplace_back("array", "uniform");
  EXPECT_THROW(Checkpoint::resume(path, other, 5), InputError);
}

TEST(Checkpoint, ExistingFilesAndNonCheckpointsAreRefused) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  { Checkpoint::create(path, kIdentity); }
  EXPECT_THROW(Checkpoint::create(path, kIdentity), InputError);  // never overwritten
  { std::ofstream(path, std::ios::trunc) << "lat_deg,lon_deg\n1,2\n"; }
  EXPECT_THROW(Checkpoint::resume(path, kIdentity, 5), InputError);
  { std::ofstream(path, std::ios::trunc); }
  EXPECT_THROW(Checkpoint::resume(path, kIdentity, 5), InputError);
}

TEST(Checkpoint, RecordsOutsideTheRunOrContradictingEachOtherAreRefused) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  {
    Checkpoint c = Checkpoint::create(path, kIdentity);
    c.append(7, valuesFor(7));
  }
  EXPECT_THROW(Checkpoint::resume(path, kIdentity, 5), InputError);
  fs::remove(path);
  {
    Checkpoint c = Checkpoint::create(path, kIdentity);
    c.append(1, valuesFor(1));
    c.append(1, valuesFor(1));  // a repeat with the same bits is harmless
  }
  EXPECT_EQ(Checkpoint::resume(path, kIdentity, 5).savedCount(), 1u);
  {
    Checkpoint c = Checkpoint::resume(path, kIdentity, 5);
    c.append(1, valuesFor(2));
  }
  EXPECT_THROW(Checkpoint::resume(path, kIdentity, 5), InputError);
}

TEST(Checkpoint, RecordsWithPartialsComeBackBitForBit) {
  TempDir dir;
  const std::string path = dir.file("run.ckpt");
  RunIdentity identity = kIdentity;
  identity.emplace_back("partials", "2");
  const auto withPartials = [](std::size_t i) {
    DirectionValues v = valuesFor(i);
    v.hasParts = true;
    v.emitterTorque_Nm = Vec3(1.0 / 7.0, 0.0, -2.5);
    for (int k = 0; k < 2; ++k) {
      DirectionValues d = valuesFor(i + 10 * static_cast<std::size_t>(k + 1));
      d.hasParts = true;
      d.thermalForce_N = Vec3(std::nextafter(0.1, 1.0), -1e-200, 3.0);
      v.partials.push_back(d);
    }
    return v;
  };
  {
    Checkpoint c = Checkpoint::create(path, identity);
    for (std::size_t i : {2u, 0u}) c.append(i, withPartials(i));
  }
  const Checkpoint c = Checkpoint::resume(path, identity, 3);
  ASSERT_EQ(c.savedCount(), 2u);
  for (std::size_t i : {0u, 2u}) {
    const DirectionValues want = withPartials(i), got = *c.saved()[i];
    ASSERT_EQ(got.partials.size(), 2u);
    EXPECT_TRUE(sameBits(got.emitterTorque_Nm, want.emitterTorque_Nm));
    for (std::size_t k = 0; k < 2; ++k) {
      EXPECT_TRUE(sameBits(got.partials[k].force_N, want.partials[k].force_N));
      EXPECT_TRUE(sameBits(got.partials[k].thermalForce_N, want.partials[k].thermalForce_N));
    }
  }
  // A header whose partials count is not a count is refused, naming its line.
  std::string text = readAll(path);
  const auto at = text.find("# partials: 2");
  ASSERT_NE(at, std::string::npos);
  for (const char* bad : {"# partials: 18446744073709551615", "# partials: -1", "# partials: two"}) {
    std::string damaged = text;
    damaged.replace(at, std::strlen("# partials: 2"), bad);
    EXPECT_THROW(parseCheckpoint(damaged, "run.ckpt"), InputError) << bad;
  }
}

}  // namespace
}  // namespace pixsrp::test
