#include "wire.hpp"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <memory>
#include <string>

namespace helmsman::recording::wire {

void Encoder::map(const Metadata& m) {
  Bytes body;
  Encoder e(body);
  for (const auto& [key, value] : m) {  // std::map: sorted by key, as the spec asks
    e.string(key);
    e.string(value);
  }
  integer(static_cast<std::uint32_t>(body.size()));
  raw(body);
}

void put_record(Bytes& out, Opcode op, const Bytes& body) {
  Encoder e(out);
  e.integer(static_cast<std::uint8_t>(op));
  e.integer(static_cast<std::uint64_t>(body.size()));
  e.raw(body);
}

Metadata Decoder::map() {
  Decoder entries(raw(integer<std::uint32_t>()), what_);
  Metadata m;
  while (!entries.done()) {
    std::string key = entries.string();
    m[key] = entries.string();
  }
  return m;
}

void Decoder::need(std::uint64_t n) const {
  if (n > bytes_.size() - pos_) {
    throw McapError("mcap: " + std::string(what_) + " record ends early");
  }
}

std::uint32_t crc32(std::uint32_t crc, std::span<const std::byte> bytes) {
  // zlib takes uInt lengths: feed large spans in pieces.
  constexpr std::size_t kPiece = 1u << 30;
  while (!bytes.empty()) {
    const std::size_t n = std::min(bytes.size(), kPiece);
    crc = static_cast<std::uint32_t>(
        ::crc32(crc, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(n)));
    bytes = bytes.subspan(n);
  }
  return crc;
}

namespace {

Bytes zstd_compress(std::span<const std::byte> in) {
  Bytes out(ZSTD_compressBound(in.size()));
  const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
  if (ZSTD_isError(n)) throw McapError(std::string("mcap: zstd: ") + ZSTD_getErrorName(n));
  out.resize(n);
  return out;
}

Bytes zstd_decompress(std::span<const std::byte> in, std::uint64_t size) {
  Bytes out(size);
  const std::size_t n = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
  if (ZSTD_isError(n)) throw McapError(std::string("mcap: zstd chunk: ") + ZSTD_getErrorName(n));
  if (n != size) throw McapError("mcap: zstd chunk decompresses to a size other than declared");
  return out;
}

Bytes lz4_compress(std::span<const std::byte> in) {
  Bytes out(LZ4F_compressFrameBound(in.size(), nullptr));
  const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
  if (LZ4F_isError(n)) throw McapError(std::string("mcap: lz4: ") + LZ4F_getErrorName(n));
  out.resize(n);
  return out;
}

Bytes lz4_decompress(std::span<const std::byte> in, std::uint64_t size) {
  LZ4F_dctx* raw_ctx = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw_ctx, LZ4F_VERSION))) {
    throw McapError("mcap: lz4: no decompression context");
  }
  std::unique_ptr<LZ4F_dctx, decltype(&LZ4F_freeDecompressionContext)> ctx(
      raw_ctx, LZ4F_freeDecompressionContext);
  Bytes out(size);
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  std::size_t hint = 1;
  while (hint != 0) {
    std::size_t src = in.size() - in_pos;
    std::size_t dst = out.size() - out_pos;
    hint =
        LZ4F_decompress(ctx.get(), out.data() + out_pos, &dst, in.data() + in_pos, &src, nullptr);
    if (LZ4F_isError(hint))
      throw McapError(std::string("mcap: lz4 chunk: ") + LZ4F_getErrorName(hint));
    in_pos += src;
    out_pos += dst;
    if (hint != 0 && src == 0 && dst == 0) throw McapError("mcap: lz4 chunk ends early");
  }
  if (out_pos != size)
    throw McapError("mcap: lz4 chunk decompresses to a size other than declared");
  return out;
}

}  // namespace

Bytes compress(Compression c, std::span<const std::byte> records) {
  switch (c) {
    case Compression::kZstd:
      return zstd_compress(records);
    case Compression::kLz4:
      return lz4_compress(records);
    case Compression::kNone:
      break;
  }
  return {records.begin(), records.end()};
}

Bytes decompress(Compression c, std::span<const std::byte> records, std::uint64_t size) {
  switch (c) {
    case Compression::kZstd:
      return zstd_decompress(records, size);
    case Compression::kLz4:
      return lz4_decompress(records, size);
    case Compression::kNone:
      break;
  }
  if (records.size() != size) throw McapError("mcap: uncompressed chunk has the wrong size");
  return {records.begin(), records.end()};
}

}  // namespace helmsman::recording::wire
