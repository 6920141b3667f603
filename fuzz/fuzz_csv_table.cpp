// The CSV table reader of every kind of table (see docs/tables.md).
#include "fuzz_target.h"
#include "pixsrp/tables/table_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) { pixsrp::readTableCsv(text, "fuzz.csv"); });
}
