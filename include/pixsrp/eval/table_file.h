#pragma once
// Reading a file's text, for pixsrp::eval. The tables are read by readTableCsv
// (pixsrp/tables/table_csv.h), readFourierJson (pixsrp/tables/fourier_json.h) and parseSpad.
#include <string>

namespace pixsrp::eval {

/// The whole of a file; throws pixsrp::InputError if it cannot be read.
std::string readFile(const std::string& path);

}  // namespace pixsrp::eval
