#pragma once
// libFuzzer targets: each feeds its bytes to one reader as the text of a file. Bad input
// must end in pixsrp::InputError and nothing else: any other exception, a crash, a leak or
// undefined behaviour (the targets are built with ASan and UBSan) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pixsrp/error.h"

namespace pixsrp::fuzz {

/// Runs `read(text)`, letting only InputError pass.
template <class Read>
int feed(const std::uint8_t* data, std::size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace pixsrp::fuzz
