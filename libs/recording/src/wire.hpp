#pragma once
// MCAP's primitive encoding: little-endian integers, uint32-prefixed strings, byte arrays
// and maps, records as <opcode u8><length u64><body>.
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "helmsman/recording/mcap.hpp"

namespace helmsman::recording::wire {

enum class Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
inline constexpr std::size_t kRecordHeaderBytes = 9;

using Bytes = std::vector<std::byte>;

class Encoder {
 public:
  explicit Encoder(Bytes& out) : out_(out) {}
  template <typename T>
  void integer(T value) {
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      out_.push_back(static_cast<std::byte>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFF));
    }
  }
  void raw(std::span<const std::byte> bytes) {
    out_.insert(out_.end(), bytes.begin(), bytes.end());
  }
  void string(std::string_view s) {
    integer(static_cast<std::uint32_t>(s.size()));
    raw(std::as_bytes(std::span(s.data(), s.size())));
  }
  void map(const Metadata& m);

 private:
  Bytes& out_;
};

// Appends one whole record (opcode, length, body) to out.
void put_record(Bytes& out, Opcode op, const Bytes& body);

class Decoder {
 public:
  Decoder(std::span<const std::byte> bytes, std::string_view what) : bytes_(bytes), what_(what) {}
  template <typename T>
  T integer() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<std::uint64_t>(bytes_[pos_ + i]) << (8 * i);
    }
    pos_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::span<const std::byte> raw(std::uint64_t n) {
    need(n);
    auto s = bytes_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::string string() {
    auto s = raw(integer<std::uint32_t>());
    return {reinterpret_cast<const char*>(s.data()), s.size()};
  }
  Metadata map();
  std::span<const std::byte> rest() { return raw(bytes_.size() - pos_); }
  bool done() const { return pos_ == bytes_.size(); }

 private:
  void need(std::uint64_t n) const;
  std::span<const std::byte> bytes_;
  std::uint64_t pos_ = 0;
  std::string_view what_;
};

// CRC-32 (ISO-HDLC, as zlib), continued from crc (0 to start).
std::uint32_t crc32(std::uint32_t crc, std::span<const std::byte> bytes);

Bytes compress(Compression c, std::span<const std::byte> records);
Bytes decompress(Compression c, std::span<const std::byte> records, std::uint64_t size);

}  // namespace helmsman::recording::wire
