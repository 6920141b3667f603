#pragma once
// SHA-256 in hex (internal): of the model file in a table's metadata and a checkpoint's identity.
#include <string>

namespace pixsrp {

/// SHA-256 of a file's bytes, in hex. Throws std::runtime_error if it cannot be read.
std::string sha256OfFile(const std::string& path);
/// SHA-256 of `bytes`, in hex.
std::string sha256OfBytes(const std::string& bytes);

}  // namespace pixsrp
