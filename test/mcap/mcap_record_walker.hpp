// A tiny MCAP reader written for the tests only, independent of the writer's code: it walks the
// records of a file (and of its chunks) and decodes the fields the tests check. It throws
// std::runtime_error on any structural problem (bad magic, a record running past the end).
#pragma once

#include <cstdint>
#include <fstream>
#include <iterator>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace orchard_nav::mcap::test {

struct RawRecord {
  std::uint8_t opcode = 0;
  std::uint64_t offset = 0;  // of the opcode byte, from the start of the file (or of the chunk)
  std::vector<std::uint8_t> content;
};

/// Cursor over little-endian bytes with bounds checks.
class Cursor {
 public:
  Cursor(const std::vector<std::uint8_t>& b, std::size_t pos = 0, std::size_t end = SIZE_MAX)
      : b_(b), pos_(pos), end_(end == SIZE_MAX ? b.size() : end) {}
  std::uint64_t le(int n) {
    need(n);
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= std::uint64_t{b_[pos_ + i]} << (8 * i);
    pos_ += n;
    return v;
  }
  std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  std::string str() {
    const auto n = u32();
    need(n);
    std::string s(b_.begin() + pos_, b_.begin() + pos_ + n);
    pos_ += n;
    return s;
  }
  std::vector<std::uint8_t> bytes(std::uint64_t n) {
    need(n);
    std::vector<std::uint8_t> v(b_.begin() + pos_, b_.begin() + pos_ + n);
    pos_ += n;
    return v;
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return end_ - pos_; }

 private:
  void need(std::uint64_t n) const {
    if (n > end_ - pos_) throw std::runtime_error("record field runs past the end");
  }
  const std::vector<std::uint8_t>& b_;
  std::size_t pos_;
  std::size_t end_;
};

inline std::vector<std::uint8_t> readFileBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open " + path);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

/// Splits `bytes[begin, end)` into records <u8 opcode><u64 length><content>.
inline std::vector<RawRecord> walkRecords(const std::vector<std::uint8_t>& bytes, std::size_t begin,
                                          std::size_t end) {
  std::vector<RawRecord> out;
  Cursor c(bytes, begin, end);
  while (c.remaining() > 0) {
    RawRecord r;
    r.offset = c.pos();
    r.opcode = c.u8();
    r.content = c.bytes(c.u64());
    out.push_back(std::move(r));
  }
  return out;
}

inline const std::vector<std::uint8_t>& magic() {
  static const std::vector<std::uint8_t> m = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};
  return m;
}

/// Checks both magics and returns the records between them (top level, chunks not opened).
inline std::vector<RawRecord> walkFile(const std::vector<std::uint8_t>& bytes) {
  const auto& m = magic();
  if (bytes.size() < 2 * m.size()) throw std::runtime_error("file shorter than two magics");
  if (!std::equal(m.begin(), m.end(), bytes.begin())) throw std::runtime_error("bad head magic");
  if (!std::equal(m.begin(), m.end(), bytes.end() - m.size())) {
    throw std::runtime_error("bad tail magic");
  }
  return walkRecords(bytes, m.size(), bytes.size() - m.size());
}

struct Schema {
  std::uint16_t id;
  std::string name, encoding, data;
};
struct Channel {
  std::uint16_t id, schema_id;
  std::string topic, encoding;
  std::map<std::string, std::string> metadata;
};
struct Message {
  std::uint16_t channel_id;
  std::uint32_t sequence;
  std::uint64_t log_time, publish_time;
  std::vector<std::uint8_t> data;
};
struct Chunk {
  std::uint64_t start_time, end_time, uncompressed_size;
  std::uint32_t crc;
  std::string compression;
  std::vector<std::uint8_t> records;
};

inline Schema decodeSchema(const std::vector<std::uint8_t>& b) {
  Cursor c(b);
  Schema s{c.u16(), c.str(), c.str(), c.str()};
  return s;
}
inline Channel decodeChannel(const std::vector<std::uint8_t>& b) {
  Cursor c(b);
  Channel ch{c.u16(), c.u16(), c.str(), c.str(), {}};
  const auto map_len = c.u32();
  const auto map_end = c.pos() + map_len;
  while (c.pos() < map_end) {
    auto k = c.str();
    ch.metadata[k] = c.str();
  }
  return ch;
}
inline Message decodeMessage(const std::vector<std::uint8_t>& b) {
  Cursor c(b);
  Message m{c.u16(), c.u32(), c.u64(), c.u64(), {}};
  m.data = c.bytes(c.remaining());
  return m;
}
inline Chunk decodeChunk(const std::vector<std::uint8_t>& b) {
  Cursor c(b);
  Chunk k{c.u64(), c.u64(), c.u64(), c.u32(), c.str(), {}};
  k.records = c.bytes(c.u64());
  return k;
}

}  // namespace orchard_nav::mcap::test
