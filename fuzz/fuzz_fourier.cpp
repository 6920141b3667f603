// pixsrp::eval's Fourier model reader (see docs/tables.md JSON).
#include "fuzz_target.h"
#include "pixsrp/eval/table_file.h"
#include "pixsrp/tables/fourier_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) { pixsrp::readFourierJson(text, "fuzz.json"); });
}
