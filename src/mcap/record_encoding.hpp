// Little-endian MCAP record encoding (private to orchard_nav_mcap). Every record is
// <opcode:u8><content length:u64><content>; strings are <u32 length><bytes>, byte arrays
// <u32 or u64 length><bytes>, maps and arrays <u32 byte length><entries>.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace orchard_nav::mcap::detail {

/// Record opcodes of MCAP spec version 0.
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

/// The 8 magic bytes that open and close every MCAP file: 0x89 "MCAP" '0' '\r' '\n'.
inline constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

/// Appends little-endian primitives to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) { le(v, 2); }
  void u32(std::uint32_t v) { le(v, 4); }
  void u64(std::uint64_t v) { le(v, 8); }
  void bytes(const void* data, std::size_t size);
  /// <u32 length><bytes>; @throws std::invalid_argument when longer than 2^32 - 1 bytes.
  void string(const std::string& s);
  /// Position where the next byte goes (for back-patching length prefixes).
  std::size_t position() const { return out_.size(); }
  /// Overwrites 4 or 8 bytes at `pos` with `v`, little-endian.
  void patchU32(std::size_t pos, std::uint32_t v);
  void patchU64(std::size_t pos, std::uint64_t v);

 private:
  void le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t>& out_;
};

/// Starts a record: writes the opcode and a placeholder length; returns the position of the
/// length field, to be passed to endRecord() once the content is written.
std::size_t beginRecord(ByteWriter& w, Opcode op);
/// Patches the content length of the record started at `length_pos`.
void endRecord(ByteWriter& w, std::size_t length_pos);

/// CRC32 (IEEE 802.3, the one zlib computes) continued from `crc` over `size` bytes.
std::uint32_t crc32Update(std::uint32_t crc, const std::uint8_t* data, std::size_t size);

}  // namespace orchard_nav::mcap::detail
