#include "pixsrp/eval/table_file.h"

#include <fstream>
#include <sstream>

#include "pixsrp/error.h"

namespace pixsrp::eval {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace pixsrp::eval
