// pixsrp::eval's SPAD reader (GMAT/STK .spo files, docs/tables.md).
#include "fuzz_target.h"
#include "pixsrp/eval/spad_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) { pixsrp::eval::parseSpad(text, "fuzz.spo"); });
}
