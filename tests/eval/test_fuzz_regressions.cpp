// Inputs the fuzzers (fuzz/) once crashed on, replayed in the main build too: each must end in an
// InputError, nothing else. fuzz/regressions/TARGET/ holds them; the checking build replays them
// under the sanitizers before every fuzz run.
#include <gtest/gtest.h>

#include <filesystem>

#include "pixsrp/error.h"
#include "pixsrp/eval/spad_file.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/fourier_json.h"
#include "pixsrp/tables/table_csv.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/geometry/spacecraft_loader.h"

namespace pixsrp::test {
namespace {

template <class Read>
void replay(const std::string& target, Read&& read) {
  const std::filesystem::path dir = std::filesystem::path(PIXSRP_FUZZ_REGRESSIONS) / target;
  if (!std::filesystem::exists(dir)) return;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    const std::string text = eval::readFile(entry.path().string());
    try {
      read(text);
    } catch (const InputError&) {
    }
  }
}

TEST(FuzzRegressions, SpadInputs) {
  replay("spad", [](const std::string& t) { eval::parseSpad(t, "fuzz.spo"); });
}

TEST(FuzzRegressions, FourierInputs) {
  replay("fourier", [](const std::string& t) { readFourierJson(t, "fuzz.json"); });
}

TEST(FuzzRegressions, CsvSpinAndSpacecraftInputs) {
  replay("csv_table", [](const std::string& t) { readTableCsv(t, "fuzz.csv"); });
  replay("spin_table", [](const std::string& t) { eval::SpinLookup::fromTable(readTableCsv(t, "fuzz.csv"), "fuzz.csv"); });
  replay("spacecraft", [](const std::string& t) { requireTraceable(parseSpacecraft(t, "fuzz.yaml", "/nonexistent-pixsrp-fuzz")); });
}

TEST(FuzzRegressions, TheFoundCasesAreInputErrors) {
  // A SPAD step beyond any angle (it was cast to int), and a JSON number beyond a double.
  EXPECT_THROW(eval::parseSpad(eval::readFile(std::string(PIXSRP_FUZZ_REGRESSIONS) + "/spad/step_beyond_int.spo"), "a.spo"), InputError);
  EXPECT_THROW(readFourierJson(eval::readFile(std::string(PIXSRP_FUZZ_REGRESSIONS) + "/fourier/number_overflow.json"), "a.json"),
               InputError);
  EXPECT_THROW(readFourierJson(R"({"format": "pixsrp-fourier", "order": 1e30})", "a.json"), InputError);
  EXPECT_THROW(readFourierJson(R"({"format": "pixsrp-fourier", "order": 2000000000})", "a.json"), InputError);
}

}  // namespace
}  // namespace pixsrp::test
