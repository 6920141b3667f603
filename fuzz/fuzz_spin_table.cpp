// pixsrp::eval's spin table reader (pixsrp spin) and the sun-angle history reader (pixsrp spinrate).
#include "fuzz_target.h"
#include "pixsrp/eval/spin_rate.h"
#include "pixsrp/eval/spin_table.h"
#include "pixsrp/tables/table_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) {
    try {
      pixsrp::eval::SpinLookup::fromTable(pixsrp::readTableCsv(text, "fuzz.csv"), "fuzz.csv").at(1.0);
    } catch (const pixsrp::InputError&) {
    }
    const pixsrp::eval::SunAngleHistory h = pixsrp::eval::parseSunAngles(text, "fuzz.csv");
    h.at_rad(1.0);
  });
}
