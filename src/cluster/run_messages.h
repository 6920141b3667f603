#pragma once
// The messages of a distributed run (direction_run.cpp), and their bytes. Ranks run the same
// build, so numbers go as their native bytes: doubles arrive bit for bit.
//   worker -> rank 0  Report: directions traced, how many more it wants, whether it is stopping
//                     on a signal of its own, whether it is its last message
//   rank 0 -> worker  Assign: direction indices to trace
//                     End: no more work; with a signal number, stop at once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

#include "pixsrp/sweep/checkpoint.h"

namespace pixsrp::detail {

enum class MessageKind : std::uint8_t { Report = 1, Assign = 2, End = 3 };

struct ReportMessage {
  std::vector<std::pair<std::size_t, DirectionValues>> results;
  std::uint64_t want = 0;
  std::int32_t stopping = 0;  // the signal this rank was stopped by, 0 = none
  bool last = false;
};

class MessageWriter {
 public:
  explicit MessageWriter(MessageKind kind) { put(static_cast<std::uint8_t>(kind)); }
  template <class T>
  MessageWriter& put(const T& value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
    return *this;
  }
  MessageWriter& put(const Vec3& v) { return put(v.x()).put(v.y()).put(v.z()); }
  std::vector<std::byte> take() { return std::move(bytes_); }

 private:
  std::vector<std::byte> bytes_;
};

class MessageReader {
 public:
  explicit MessageReader(const std::vector<std::byte>& bytes) : bytes_(bytes) {}
  MessageKind kind() { return static_cast<MessageKind>(get<std::uint8_t>()); }
  template <class T>
  T get() {
    if (at_ + sizeof(T) > bytes_.size()) throw std::logic_error("a run message ended early");
    T value;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  Vec3 getVec3() {
    const double x = get<double>(), y = get<double>(), z = get<double>();
    return Vec3(x, y, z);
  }

 private:
  const std::vector<std::byte>& bytes_;
  std::size_t at_ = 0;
};

inline std::vector<std::byte> encodeReport(const ReportMessage& m) {
  MessageWriter w(MessageKind::Report);
  w.put(m.want).put(m.stopping).put(static_cast<std::uint8_t>(m.last)).put(static_cast<std::uint64_t>(m.results.size()));
  for (const auto& [index, v] : m.results) {
    w.put(static_cast<std::uint64_t>(index)).put(static_cast<std::uint8_t>(v.hasParts)).put(static_cast<std::uint64_t>(v.partials.size()));
    for (const Vec3* x : v.vectors()) w.put(*x);
    for (const DirectionValues& d : v.partials)
      for (const Vec3* x : d.vectors()) w.put(*x);
  }
  return w.take();
}

/// The report after its kind byte.
inline ReportMessage decodeReport(MessageReader& r) {
  ReportMessage m;
  m.want = r.get<std::uint64_t>();
  m.stopping = r.get<std::int32_t>();
  m.last = r.get<std::uint8_t>() != 0;
  const auto n = r.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < n; ++k) {
    const auto index = static_cast<std::size_t>(r.get<std::uint64_t>());
    DirectionValues v;
    v.hasParts = r.get<std::uint8_t>() != 0;
    v.partials.resize(r.get<std::uint64_t>());
    for (Vec3* x : v.vectors()) *x = r.getVec3();
    for (DirectionValues& d : v.partials) {
      d.hasParts = v.hasParts;
      for (Vec3* x : d.vectors()) *x = r.getVec3();
    }
    m.results.emplace_back(index, v);
  }
  return m;
}

inline std::vector<std::byte> encodeAssign(const std::vector<std::size_t>& indices) {
  MessageWriter w(MessageKind::Assign);
  w.put(static_cast<std::uint64_t>(indices.size()));
  for (const std::size_t i : indices) w.put(static_cast<std::uint64_t>(i));
  return w.take();
}

inline std::vector<std::size_t> decodeAssign(MessageReader& r) {
  std::vector<std::size_t> indices(static_cast<std::size_t>(r.get<std::uint64_t>()));
  for (auto& i : indices) i = static_cast<std::size_t>(r.get<std::uint64_t>());
  return indices;
}

inline std::vector<std::byte> encodeEnd(std::int32_t signal) { return MessageWriter(MessageKind::End).put(signal).take(); }

}  // namespace pixsrp::detail
