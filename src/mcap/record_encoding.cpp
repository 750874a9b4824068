#include "record_encoding.hpp"

#include <zlib.h>

#include <limits>
#include <stdexcept>

namespace orchard_nav::mcap::detail {

void ByteWriter::bytes(const void* data, std::size_t size) {
  if (size == 0) return;
  const auto* p = static_cast<const std::uint8_t*>(data);
  out_.insert(out_.end(), p, p + size);
}

void ByteWriter::string(const std::string& s) {
  if (s.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::invalid_argument("MCAP string longer than 2^32 - 1 bytes");
  }
  u32(static_cast<std::uint32_t>(s.size()));
  bytes(s.data(), s.size());
}

void ByteWriter::patchU32(std::size_t pos, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.at(pos + i) = static_cast<std::uint8_t>(v >> (8 * i));
}

void ByteWriter::patchU64(std::size_t pos, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.at(pos + i) = static_cast<std::uint8_t>(v >> (8 * i));
}

std::size_t beginRecord(ByteWriter& w, Opcode op) {
  w.u8(static_cast<std::uint8_t>(op));
  const std::size_t length_pos = w.position();
  w.u64(0);
  return length_pos;
}

void endRecord(ByteWriter& w, std::size_t length_pos) {
  w.patchU64(length_pos, static_cast<std::uint64_t>(w.position() - length_pos - 8));
}

std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t size) {
  // zlib's crc32 takes uInt lengths: feed large buffers in slices.
  constexpr std::size_t kSlice = 1u << 30;
  uLong c = crc;
  while (size > 0) {
    const std::size_t n = size < kSlice ? size : kSlice;
    c = ::crc32(c, data, static_cast<uInt>(n));
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace orchard_nav::mcap::detail
