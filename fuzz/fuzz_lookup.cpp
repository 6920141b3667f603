// pixsrp::eval's lookup calls: a table read from the tail of the input (CSV, SPAD or Fourier JSON,
// by content, as SrpLookup::load tells them apart), then evaluated at the Sun vector, latitude,
// longitude, EPS angle, distance, mass and flux read from the first 72 bytes as doubles: NaN,
// infinities, zero, denormals and huge values included. Bad arguments must end in InputError.
#include <cstring>

#include "fuzz_target.h"
#include "pixsrp/eval/srp_lookup.h"

namespace {

constexpr std::size_t kArguments = 8;  // sun x, y, z, lat, lon, eps, distance, mass

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  double a[kArguments + 1] = {};
  const std::size_t head = std::min(size, sizeof a);
  std::memcpy(a, data, head);
  return pixsrp::fuzz::feed(data + head, size - head, [&](const std::string& text) {
    using pixsrp::eval::SrpLookup;
    const double flux = a[kArguments];
    const auto first = text.find_first_not_of(" \t\r\n");
    const SrpLookup lookup = first != std::string::npos && text[first] == '{' ? SrpLookup::fromFourierJson(text, "fuzz", flux)
                             : text.find("Analysis Type") != std::string::npos ? SrpLookup::fromSpad(text, "fuzz", flux)
                                                                                : SrpLookup::fromCsv(text, "fuzz", flux);
    for (const auto& call : {0, 1, 2}) {
      try {
        if (call == 0) lookup.atSun(pixsrp::Vec3(a[0], a[1], a[2]), a[6], a[7]);
        if (call == 1) lookup.atLatLon(a[3], a[4], a[6], a[7]);
        if (call == 2) lookup.atEps(a[5], a[6], a[7]);
      } catch (const pixsrp::InputError&) {
      }
    }
  });
}
