// Writes MCAP files and parses them back with the independent walker in mcap_record_walker.hpp,
// checking the layout the spec prescribes: magics, record order, lengths, offsets, CRCs.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include <unistd.h>

#include "mcap_record_walker.hpp"
#include "orchard_nav/mcap/mcap_writer.hpp"

namespace orchard_nav::mcap {
namespace {

namespace fs = std::filesystem;
using test::Cursor;
using test::RawRecord;

constexpr std::uint8_t kHeader = 0x01, kFooter = 0x02, kSchemaOp = 0x03, kChannelOp = 0x04,
                       kMessageOp = 0x05, kChunkOp = 0x06, kMessageIndex = 0x07, kChunkIndex = 0x08,
                       kStatistics = 0x0B, kSummaryOffset = 0x0E, kDataEnd = 0x0F;

std::uint32_t zlibCrc(const std::uint8_t* p, std::size_t n) {
  return static_cast<std::uint32_t>(crc32(0L, p, static_cast<uInt>(n)));
}

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() /
         ("orchard_nav_test_" + std::to_string(::getpid()) + "_" + name);
}

std::vector<std::uint8_t> payload(std::size_t n, std::uint8_t seed) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return v;
}

// A file with 3 schemas, 4 channels (one schemaless, one never written) and 60 messages on two
// channels, with 512-byte chunks so there are several chunks.
struct Fixture {
  fs::path path = tempFile("layout.mcap");
  std::vector<test::Message> written;

  Fixture() {
    McapWriterOptions opt;
    opt.chunk_size_bytes = 512;
    McapWriter w(path.string(), opt);
    const auto s_twist =
        w.addSchema("geometry_msgs/msg/Twist", kRos2SchemaEncoding,
                    "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular\n");
    const auto s_str = w.addSchema("std_msgs/msg/String", kRos2SchemaEncoding, "string data\n");
    w.addSchema("std_msgs/msg/Empty", kRos2SchemaEncoding, "");
    const auto c_cmd =
        w.addChannel("/cmd_vel", s_twist, kCdrMessageEncoding, {{kOfferedQosProfilesKey, ""}});
    const auto c_str = w.addChannel("/chatter", s_str, kCdrMessageEncoding, {});
    w.addChannel("/raw", 0, "application/octet-stream", {{"a", "b"}});
    w.addChannel("/unused", s_str, kCdrMessageEncoding, {});
    for (std::uint32_t i = 0; i < 60; ++i) {
      const std::uint16_t ch = (i % 3 == 0) ? c_str : c_cmd;
      const auto data = payload(i % 3 == 0 ? 13 : 52, static_cast<std::uint8_t>(i));
      const std::uint64_t t = 1'000'000'000ull + 100'000'000ull * i;
      w.write(ch, i, t, t - 5, data);
      written.push_back({ch, i, t, t - 5, data});
    }
    w.close();
  }
  ~Fixture() { fs::remove(path); }
};

TEST(McapWriterLayout, RecordSequenceFollowsTheSpec) {
  Fixture f;
  const auto bytes = test::readFileBytes(f.path.string());
  const auto records = test::walkFile(bytes);  // throws on bad magic or overlong record
  ASSERT_GE(records.size(), 4u);

  // Header first: profile "ros2", library "orchard_nav".
  ASSERT_EQ(records.front().opcode, kHeader);
  Cursor h(records.front().content);
  EXPECT_EQ(h.str(), "ros2");
  EXPECT_EQ(h.str(), "orchard_nav");

  // Data section: (Chunk MessageIndex+)+ then DataEnd; summary: 3 Schema, 4 Channel,
  // 1 Statistics, one ChunkIndex per chunk, then 4 SummaryOffset and the Footer.
  std::size_t i = 1, chunks = 0;
  while (records[i].opcode == kChunkOp) {
    ++chunks;
    ++i;
    ASSERT_EQ(records[i].opcode, kMessageIndex) << "a MessageIndex follows each chunk";
    while (records[i].opcode == kMessageIndex) ++i;
  }
  EXPECT_GE(chunks, 5u) << "60 messages of >= 40 bytes with 512-byte chunks";
  const std::vector<std::uint8_t> expected_tail_head = {kDataEnd,   kSchemaOp,  kSchemaOp,
                                                        kSchemaOp,  kChannelOp, kChannelOp,
                                                        kChannelOp, kChannelOp, kStatistics};
  for (std::size_t k = 0; k < expected_tail_head.size(); ++k) {
    EXPECT_EQ(records.at(i + k).opcode, expected_tail_head[k]) << "record " << i + k;
  }
  i += expected_tail_head.size();
  for (std::size_t k = 0; k < chunks; ++k) EXPECT_EQ(records.at(i + k).opcode, kChunkIndex);
  i += chunks;
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(records.at(i + k).opcode, kSummaryOffset);
  i += 4;
  EXPECT_EQ(records.at(i).opcode, kFooter);
  EXPECT_EQ(i + 1, records.size());
}

TEST(McapWriterLayout, ChunksHoldEveryMessageWithCorrectCrcAndIndexes) {
  Fixture f;
  const auto bytes = test::readFileBytes(f.path.string());
  const auto records = test::walkFile(bytes);
  std::vector<test::Message> read;
  std::set<std::uint16_t> channels_seen, schemas_seen;
  for (std::size_t i = 0; i < records.size(); ++i) {
    if (records[i].opcode != kChunkOp) continue;
    const auto chunk = test::decodeChunk(records[i].content);
    EXPECT_EQ(chunk.compression, "");
    EXPECT_EQ(chunk.uncompressed_size, chunk.records.size());
    EXPECT_EQ(chunk.crc, zlibCrc(chunk.records.data(), chunk.records.size()));
    std::map<std::uint64_t, std::uint64_t> time_at_offset;
    std::uint64_t t_min = UINT64_MAX, t_max = 0;
    for (const auto& r : test::walkRecords(chunk.records, 0, chunk.records.size())) {
      if (r.opcode == kSchemaOp) schemas_seen.insert(test::decodeSchema(r.content).id);
      if (r.opcode == kChannelOp) {
        const auto c = test::decodeChannel(r.content);
        EXPECT_TRUE(c.schema_id == 0 || schemas_seen.count(c.schema_id)) << "schema before channel";
        channels_seen.insert(c.id);
      }
      if (r.opcode == kMessageOp) {
        auto m = test::decodeMessage(r.content);
        EXPECT_TRUE(channels_seen.count(m.channel_id)) << "channel before its first message";
        time_at_offset[r.offset] = m.log_time;
        t_min = std::min(t_min, m.log_time);
        t_max = std::max(t_max, m.log_time);
        read.push_back(std::move(m));
      }
    }
    EXPECT_EQ(chunk.start_time, t_min);
    EXPECT_EQ(chunk.end_time, t_max);
    // The MessageIndex records after the chunk point at the messages' offsets in the chunk.
    std::size_t indexed = 0;
    for (std::size_t j = i + 1; j < records.size() && records[j].opcode == kMessageIndex; ++j) {
      Cursor c(records[j].content);
      c.u16();
      const auto n = c.u32() / 16;
      for (std::uint32_t k = 0; k < n; ++k) {
        const auto t = c.u64();
        const auto off = c.u64();
        ASSERT_TRUE(time_at_offset.count(off)) << "index offset " << off << " is not a message";
        EXPECT_EQ(time_at_offset[off], t);
        ++indexed;
      }
    }
    EXPECT_EQ(indexed, time_at_offset.size());
  }
  ASSERT_EQ(read.size(), f.written.size());
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_EQ(read[k].channel_id, f.written[k].channel_id);
    EXPECT_EQ(read[k].sequence, f.written[k].sequence);
    EXPECT_EQ(read[k].log_time, f.written[k].log_time);
    EXPECT_EQ(read[k].publish_time, f.written[k].publish_time);
    EXPECT_EQ(read[k].data, f.written[k].data);
  }
  EXPECT_EQ(schemas_seen, (std::set<std::uint16_t>{1, 2})) << "the unused schema 3 is summary-only";
  EXPECT_EQ(channels_seen, (std::set<std::uint16_t>{1, 2})) << "never-written channels: summary";
}

TEST(McapWriterLayout, SummaryFooterOffsetsAndCrcsAreConsistent) {
  Fixture f;
  const auto bytes = test::readFileBytes(f.path.string());
  const auto records = test::walkFile(bytes);
  std::map<std::uint64_t, const RawRecord*> at;
  for (const auto& r : records) at[r.offset] = &r;

  const RawRecord& footer = records.back();
  Cursor fc(footer.content);
  const auto summary_start = fc.u64();
  const auto summary_offset_start = fc.u64();
  const auto summary_crc = fc.u32();
  ASSERT_TRUE(at.count(summary_start));
  ASSERT_TRUE(at.count(summary_offset_start));
  EXPECT_EQ(at[summary_start]->opcode, kSchemaOp);
  EXPECT_EQ(at[summary_offset_start]->opcode, kSummaryOffset);
  // Summary CRC: bytes from summary_start through the footer's summary_offset_start field.
  const std::size_t crc_end = footer.offset + 1 + 8 + 8 + 8;
  EXPECT_EQ(summary_crc, zlibCrc(bytes.data() + summary_start, crc_end - summary_start));

  // DataEnd CRC: every byte before the DataEnd record, magic and header included.
  const RawRecord* data_end = nullptr;
  for (const auto& r : records) {
    if (r.opcode == kDataEnd) data_end = &r;
  }
  ASSERT_NE(data_end, nullptr);
  EXPECT_EQ(Cursor(data_end->content).u32(), zlibCrc(bytes.data(), data_end->offset));
  EXPECT_EQ(data_end->offset + 1 + 8 + 4, summary_start) << "summary starts right after DataEnd";

  // Each SummaryOffset spans exactly the records of its group.
  std::set<std::uint8_t> groups;
  for (const auto& r : records) {
    if (r.opcode != kSummaryOffset) continue;
    Cursor c(r.content);
    const auto op = c.u8();
    const auto start = c.u64();
    const auto length = c.u64();
    groups.insert(op);
    ASSERT_TRUE(at.count(start));
    std::uint64_t pos = start;
    while (pos < start + length) {
      ASSERT_TRUE(at.count(pos)) << "group boundary inside a record";
      EXPECT_EQ(at[pos]->opcode, op);
      pos += 1 + 8 + at[pos]->content.size();
    }
    EXPECT_EQ(pos, start + length);
  }
  EXPECT_EQ(groups, (std::set<std::uint8_t>{kSchemaOp, kChannelOp, kStatistics, kChunkIndex}));

  // Each ChunkIndex points at its chunk and at that chunk's MessageIndex records.
  for (const auto& r : records) {
    if (r.opcode != kChunkIndex) continue;
    Cursor c(r.content);
    c.u64();
    c.u64();
    const auto chunk_offset = c.u64();
    const auto chunk_length = c.u64();
    ASSERT_TRUE(at.count(chunk_offset));
    EXPECT_EQ(at[chunk_offset]->opcode, kChunkOp);
    EXPECT_EQ(chunk_length, 1 + 8 + at[chunk_offset]->content.size());
    const auto map_bytes = c.u32();
    std::uint64_t index_total = 0;
    for (std::uint32_t k = 0; k < map_bytes / 10; ++k) {
      const auto channel = c.u16();
      const auto off = c.u64();
      ASSERT_TRUE(at.count(off));
      EXPECT_EQ(at[off]->opcode, kMessageIndex);
      EXPECT_EQ(Cursor(at[off]->content).u16(), channel);
      index_total += 1 + 8 + at[off]->content.size();
    }
    EXPECT_EQ(c.u64(), index_total) << "message_index_length";
    EXPECT_EQ(c.str(), "");
    const auto compressed = c.u64();
    EXPECT_EQ(compressed, c.u64());
  }
}

TEST(McapWriterLayout, StatisticsCountEverything) {
  Fixture f;
  const auto records = test::walkFile(test::readFileBytes(f.path.string()));
  std::size_t chunks = 0;
  for (const auto& r : records) chunks += r.opcode == kChunkOp;
  for (const auto& r : records) {
    if (r.opcode != kStatistics) continue;
    Cursor c(r.content);
    EXPECT_EQ(c.u64(), 60u);  // messages
    EXPECT_EQ(c.u16(), 3u);   // schemas
    EXPECT_EQ(c.u32(), 4u);   // channels
    EXPECT_EQ(c.u32(), 0u);   // attachments
    EXPECT_EQ(c.u32(), 0u);   // metadata
    EXPECT_EQ(c.u32(), chunks);
    EXPECT_EQ(c.u64(), 1'000'000'000ull);  // first log time
    EXPECT_EQ(c.u64(), 6'900'000'000ull);  // last log time: 1 s + 59 * 0.1 s
    // Channel counts: i % 3 == 0 -> /chatter (id 2): 20 messages; /cmd_vel (id 1): 40.
    EXPECT_EQ(c.u32(), 2u * 10u);
    EXPECT_EQ(c.u16(), 1u);
    EXPECT_EQ(c.u64(), 40u);
    EXPECT_EQ(c.u16(), 2u);
    EXPECT_EQ(c.u64(), 20u);
    return;
  }
  FAIL() << "no Statistics record";
}

TEST(McapWriter, EmptyFileIsValid) {
  const auto path = tempFile("empty.mcap");
  { McapWriter w(path.string()); }  // destructor closes
  const auto records = test::walkFile(test::readFileBytes(path.string()));
  // Header, DataEnd, Statistics, SummaryOffset(Statistics), Footer.
  std::vector<std::uint8_t> ops;
  for (const auto& r : records) ops.push_back(r.opcode);
  EXPECT_EQ(ops,
            (std::vector<std::uint8_t>{kHeader, kDataEnd, kStatistics, kSummaryOffset, kFooter}));
  fs::remove(path);
}

TEST(McapWriter, BadUseThrowsClearErrors) {
  const auto path = tempFile("errors.mcap");
  McapWriter w(path.string());
  EXPECT_THROW(w.addSchema("", "ros2msg", ""), std::invalid_argument);
  EXPECT_THROW(w.addChannel("", 0, "cdr"), std::invalid_argument);
  EXPECT_THROW(w.addChannel("/x", 7, "cdr"), std::invalid_argument);
  EXPECT_THROW(w.write(1, 0, 0, 0, {}), std::invalid_argument);  // no channel 1 yet
  const auto c = w.addChannel("/x", 0, "cdr");
  EXPECT_THROW(w.write(c, 0, 0, 0, nullptr, 4), std::invalid_argument);
  w.close();
  w.close();  // idempotent
  EXPECT_THROW(w.write(c, 0, 0, 0, {}), std::logic_error);
  EXPECT_THROW(w.addSchema("a", "b", "c"), std::logic_error);
  fs::remove(path);

  McapWriterOptions bad;
  bad.chunk_size_bytes = 0;
  EXPECT_THROW(McapWriter(tempFile("never.mcap").string(), bad), std::invalid_argument);
}

TEST(McapWriter, UnwritablePathNamesThePath) {
  const std::string path = "/nonexistent-dir-orchard-nav/x.mcap";
  try {
    McapWriter w(path);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orchard_nav::mcap
