// pixsrp::eval's CSV table reader (see docs/tables.md) and the lookup built on what it read.
#include "fuzz_target.h"
#include "pixsrp/eval/table_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) { pixsrp::eval::parseCsvTable(text, "fuzz.csv"); });
}
