// pixsrp::eval's Earth radiation response reader (pixsrp erp --response) and its lookup.
#include "fuzz_target.h"
#include "pixsrp/earth/erp_response.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return pixsrp::fuzz::feed(data, size, [](const std::string& text) {
    const pixsrp::ErpLookup lookup(pixsrp::readErpResponseCsv(text, "fuzz.csv"));
    lookup.atBody(pixsrp::Vec3(0.3, 0.1, -0.9), lookup.table().minAltitude_m * 1.1, pixsrp::EarthModel::uniform(), pixsrp::Vec3::UnitZ(), 1361.0);
  });
}
