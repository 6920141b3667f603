// The checkpoint reader (--resume): a torn or damaged end is left out, anything else that is not
// a checkpoint is an InputError.
#include "fuzz_target.h"
#include "pixsrp/sweep/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) {
    const pixsrp::CheckpointContents c = pixsrp::parseCheckpoint(text, "fuzz.ckpt");
    if (c.validBytes > text.size()) __builtin_trap();
  });
}
