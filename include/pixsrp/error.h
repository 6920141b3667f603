#pragma once
#include <stdexcept>
#include <string>

namespace pixsrp {

/// Bad input: a spacecraft file, a mesh or a command-line value that cannot be used.
/// Carries the file and (1-based, 0 = unknown) line so `main` prints `file:line: error: ...`.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line), message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& message) {
    std::string where = file.empty() ? std::string() : file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
    return where + "error: " + message;
  }
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace pixsrp
