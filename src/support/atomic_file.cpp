#include "support/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pixsrp {

void writeFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary) {
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  try {
    std::ofstream out(temp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    write(out);
    out.close();
    if (!out) throw std::runtime_error("writing '" + path + "' failed");
    std::filesystem::rename(temp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

}  // namespace pixsrp
