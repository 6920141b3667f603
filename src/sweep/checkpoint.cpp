#include "pixsrp/sweep/checkpoint.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "pixsrp/error.h"

namespace pixsrp {
namespace {

constexpr const char* kMagic = "# pixsrp checkpoint 1";

std::uint32_t crcOf(const char* data, std::size_t size) {
  return static_cast<std::uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(data), static_cast<uInt>(size)));
}

// A record holds the total (9 values), then, for a model with thermal re-radiation or emitters,
// the parts' force and torque (12 more).
// With partials, each parameter's derivatives of those follow, in the same order.
std::string recordLine(std::size_t index, const DirectionValues& v) {
  std::string body = fmt::format("{}", index);
  const auto put = [&](const DirectionValues& x) {
    const auto vectors = x.vectors();
    for (std::size_t i = 0; i < v.vectorCount(); ++i)
      for (int k = 0; k < 3; ++k) body += fmt::format(" {:a}", (*vectors[i])[k]);
  };
  put(v);
  for (const DirectionValues& d : v.partials) put(d);
  return body + fmt::format(" {:08x}\n", crcOf(body.data(), body.size()));
}

/// One record line (without its newline), or nothing when it is not a whole, intact record.
std::optional<std::pair<std::size_t, DirectionValues>> parseRecord(const std::string& line, std::size_t partials) {
  const auto lastSpace = line.rfind(' ');
  if (lastSpace == std::string::npos || line.size() - lastSpace - 1 != 8) return std::nullopt;
  char* end = nullptr;
  const unsigned long crc = std::strtoul(line.c_str() + lastSpace + 1, &end, 16);
  if (end != line.c_str() + line.size() || crc != crcOf(line.data(), lastSpace)) return std::nullopt;
  const char* p = line.c_str();
  const unsigned long long index = std::strtoull(p, &end, 10);
  if (end == p || *end != ' ') return std::nullopt;
  std::vector<double> x;
  const std::size_t blocks = 1 + partials;
  while (end != line.c_str() + lastSpace && x.size() < 21 * blocks) {
    p = end;
    x.push_back(std::strtod(p, &end));
    if (end == p || !std::isfinite(x.back())) return std::nullopt;
  }
  if (end != line.c_str() + lastSpace || (x.size() != 9 * blocks && x.size() != 21 * blocks)) return std::nullopt;
  const std::size_t per = x.size() / blocks;
  const auto read = [&](std::size_t block) {
    DirectionValues v;
    v.hasParts = per == 21;
    const auto vectors = v.vectors();
    for (std::size_t i = 0; 3 * i < per; ++i) {
      const double* a = &x[block * per + 3 * i];
      *vectors[i] = Vec3(a[0], a[1], a[2]);
    }
    return v;
  };
  DirectionValues v = read(0);
  for (std::size_t b = 1; b < blocks; ++b) v.partials.push_back(read(b));
  return std::make_pair(static_cast<std::size_t>(index), v);
}

bool sameBits(const DirectionValues& a, const DirectionValues& b) {
  if (a.hasParts != b.hasParts || a.partials.size() != b.partials.size()) return false;
  const auto va = a.vectors(), vb = b.vectors();
  for (std::size_t i = 0; i < va.size(); ++i)
    if (std::memcmp(va[i]->data(), vb[i]->data(), sizeof(double) * 3) != 0) return false;
  for (std::size_t i = 0; i < a.partials.size(); ++i)
    if (!sameBits(a.partials[i], b.partials[i])) return false;
  return true;
}

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void writeAll(int fd, const std::string& bytes, const std::string& path) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(fmt::format("writing the checkpoint '{}' failed: {}", path, std::strerror(errno)));
    written += static_cast<std::size_t>(n);
  }
}

/// The directory holding `path`, synced so that a rename into it is on the disk.
void syncDirectoryOf(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

std::string readWhole(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, 0, fmt::format("cannot read the checkpoint: {}", std::strerror(errno)));
  std::string text;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) text.append(buffer, n);
  std::fclose(f);
  return text;
}

}  // namespace

CheckpointContents parseCheckpoint(const std::string& text, const std::string& fileName) {
  CheckpointContents c;
  std::size_t pos = 0;
  int lineNo = 0;
  bool magic = false, inRecords = false;
  std::size_t partials = 0;  // of each record: the `partials` header line
  while (pos < text.size()) {
    const std::size_t newline = text.find('\n', pos);
    ++lineNo;
    if (newline == std::string::npos) {  // a last line without its newline: torn
      ++c.discardedLines;
      break;
    }
    const std::string line = text.substr(pos, newline - pos);
    if (!inRecords && !line.empty() && line[0] == '#') {
      if (!magic) {
        if (line != kMagic) throw InputError(fileName, lineNo, fmt::format("not a pixsrp checkpoint (the first line must be '{}')", kMagic));
        magic = true;
      } else {
        const auto colon = line.find(": ");
        if (line.size() < 3 || line[1] != ' ' || colon == std::string::npos)
          throw InputError(fileName, lineNo, "a header line must read '# key: value'");
        c.identity.emplace_back(line.substr(2, colon - 2), line.substr(colon + 2));
        if (c.identity.back().first == "partials") {  // how many each record holds: a count, not anything
          const std::string& n = c.identity.back().second;
          char* end = nullptr;
          const unsigned long long count = std::strtoull(n.c_str(), &end, 10);
          if (n.empty() || *end != '\0' || n[0] == '-' || count < 1 || count > 100000)
            throw InputError(fileName, lineNo, fmt::format("'partials: {}' must be the number of parameters (1 to 100000)", n));
          partials = static_cast<std::size_t>(count);
        }
      }
      pos = newline + 1;
      c.validBytes = pos;
      continue;
    }
    if (!magic) throw InputError(fileName, lineNo, fmt::format("not a pixsrp checkpoint (the first line must be '{}')", kMagic));
    inRecords = true;
    const auto record = parseRecord(line, partials);
    if (!record) {  // where a killed run or a lost write stopped: it and what follows are left out
      for (std::size_t p = pos; p < text.size(); p = text.find('\n', p), p = p == std::string::npos ? text.size() : p + 1)
        ++c.discardedLines;
      break;
    }
    c.records.push_back(*record);
    pos = newline + 1;
    c.validBytes = pos;
  }
  if (!magic) throw InputError(fileName, 0, "the checkpoint is empty");
  return c;
}

Checkpoint::Checkpoint(std::string path, int fd) : path_(std::move(path)), fd_(fd), lastSync_s_(now_s()) {}

Checkpoint::Checkpoint(Checkpoint&& other) noexcept
    : path_(std::move(other.path_)),
      fd_(std::exchange(other.fd_, -1)),
      lastSync_s_(other.lastSync_s_),
      saved_(std::move(other.saved_)),
      savedCount_(other.savedCount_),
      discardedLines_(other.discardedLines_) {}

Checkpoint::~Checkpoint() {
  if (fd_ >= 0) {
    ::fsync(fd_);
    ::close(fd_);
  }
}

Checkpoint Checkpoint::create(const std::string& path, const RunIdentity& identity) {
  if (std::filesystem::exists(path))
    throw InputError(path, 0, "the checkpoint exists: add --resume to continue its run, or remove it");
  std::string header = std::string(kMagic) + "\n";
  for (const auto& [key, value] : identity) header += fmt::format("# {}: {}\n", key, value);
  // The header is whole or absent: written to a temporary name, synced, renamed into place.
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  const int tempFd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (tempFd < 0) throw InputError(path, 0, fmt::format("cannot create the checkpoint: {}", std::strerror(errno)));
  try {
    writeAll(tempFd, header, path);
    if (::fsync(tempFd) != 0) throw std::runtime_error(fmt::format("syncing the checkpoint '{}' failed", path));
  } catch (...) {
    ::close(tempFd);
    ::unlink(temp.c_str());
    throw;
  }
  ::close(tempFd);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    ::unlink(temp.c_str());
    throw InputError(path, 0, fmt::format("cannot create the checkpoint: {}", std::strerror(errno)));
  }
  syncDirectoryOf(path);
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND);
  if (fd < 0) throw InputError(path, 0, fmt::format("cannot open the checkpoint: {}", std::strerror(errno)));
  return Checkpoint(path, fd);
}

Checkpoint Checkpoint::resume(const std::string& path, const RunIdentity& identity, std::size_t directions) {
  const CheckpointContents c = parseCheckpoint(readWhole(path), path);
  for (std::size_t i = 0; i < std::max(identity.size(), c.identity.size()); ++i) {
    const std::string key = i < identity.size() ? identity[i].first : c.identity[i].first;
    const std::string here = i < identity.size() && identity[i].first == key ? identity[i].second : "(none)";
    const std::string there = i < c.identity.size() && c.identity[i].first == key ? c.identity[i].second : "(none)";
    if (here != there)
      throw InputError(path, 0, fmt::format("the checkpoint is of another run: its {} is '{}', this run's is '{}'", key, there, here));
  }
  std::vector<std::optional<DirectionValues>> saved(directions);
  std::size_t count = 0;
  for (const auto& [index, values] : c.records) {
    if (index >= directions)
      throw InputError(path, 0, fmt::format("direction {} is saved, but the run has {} directions", index, directions));
    if (saved[index] && !sameBits(*saved[index], values))
      throw InputError(path, 0, fmt::format("direction {} is saved twice with different values", index));
    if (!saved[index]) ++count;
    saved[index] = values;
  }
  // What a killed run left half-written is cut off before anything is appended after it.
  if (c.validBytes < std::filesystem::file_size(path) && ::truncate(path.c_str(), static_cast<off_t>(c.validBytes)) != 0)
    throw InputError(path, 0, fmt::format("cannot cut the checkpoint's torn end: {}", std::strerror(errno)));
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND);
  if (fd < 0) throw InputError(path, 0, fmt::format("cannot open the checkpoint to append: {}", std::strerror(errno)));
  Checkpoint checkpoint(path, fd);
  checkpoint.saved_ = std::move(saved);
  checkpoint.savedCount_ = count;
  checkpoint.discardedLines_ = c.discardedLines;
  return checkpoint;
}

void Checkpoint::append(std::size_t index, const DirectionValues& values) {
  writeAll(fd_, recordLine(index, values), path_);
  if (const double t = now_s(); t - lastSync_s_ >= 1.0) {
    ::fdatasync(fd_);
    lastSync_s_ = t;
  }
}

void Checkpoint::sync() {
  if (::fdatasync(fd_) != 0) throw std::runtime_error(fmt::format("syncing the checkpoint '{}' failed: {}", path_, std::strerror(errno)));
  lastSync_s_ = now_s();
}

}  // namespace pixsrp
