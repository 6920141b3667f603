// The spacecraft file reader (see docs/spacecraft-file.md) and the fast model checks run before tracing.
#include "fuzz_target.h"
#include "pixsrp/geometry/model_check.h"
#include "pixsrp/geometry/spacecraft_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) {
    // Mesh paths resolve against an empty folder: the fuzzer reads no file of the machine's.
    const pixsrp::Spacecraft craft = pixsrp::parseSpacecraft(text, "fuzz.yaml", "/nonexistent-pixsrp-fuzz");
    pixsrp::requireTraceable(craft);
  });
}
