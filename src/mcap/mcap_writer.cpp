#include "orchard_nav/mcap/mcap_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "record_encoding.hpp"

namespace orchard_nav::mcap {

using detail::beginRecord;
using detail::ByteWriter;
using detail::endRecord;
using detail::Opcode;

namespace {

void encodeSchema(ByteWriter& w, std::uint16_t id, const std::string& name,
                  const std::string& encoding, const std::string& data) {
  const auto len = beginRecord(w, Opcode::kSchema);
  w.u16(id);
  w.string(name);
  w.string(encoding);
  w.string(data);  // data: <u32 length><bytes>, the same layout as a string
  endRecord(w, len);
}

void encodeChannel(ByteWriter& w, std::uint16_t id, std::uint16_t schema_id,
                   const std::string& topic, const std::string& message_encoding,
                   const std::map<std::string, std::string>& metadata) {
  const auto len = beginRecord(w, Opcode::kChannel);
  w.u16(id);
  w.u16(schema_id);
  w.string(topic);
  w.string(message_encoding);
  const auto map_len = w.position();
  w.u32(0);
  for (const auto& [key, value] : metadata) {
    w.string(key);
    w.string(value);
  }
  w.patchU32(map_len, static_cast<std::uint32_t>(w.position() - map_len - 4));
  endRecord(w, len);
}

template <typename Key>
void encodeU64Map(ByteWriter& w, const std::map<Key, std::uint64_t>& m) {
  w.u32(static_cast<std::uint32_t>(m.size() * (sizeof(Key) + 8)));
  for (const auto& [key, value] : m) {
    if constexpr (sizeof(Key) == 2) {
      w.u16(key);
    } else {
      w.u32(key);
    }
    w.u64(value);
  }
}

}  // namespace

void McapWriterOptions::validate() const {
  if (chunk_size_bytes < 1 || chunk_size_bytes > (std::size_t{1} << 31)) {
    throw std::invalid_argument("McapWriterOptions.chunk_size_bytes: expected 1 .. 2^31, got " +
                                std::to_string(chunk_size_bytes));
  }
}

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  options_.validate();
  file_.open(path_, std::ios::binary | std::ios::trunc | std::ios::out);
  if (!file_) {
    throw std::runtime_error("McapWriter: cannot open '" + path_ +
                             "' for writing: " + std::strerror(errno));
  }
  open_ = true;
  std::vector<std::uint8_t> bytes;
  ByteWriter w(bytes);
  w.bytes(detail::kMagic, sizeof(detail::kMagic));
  const auto len = beginRecord(w, Opcode::kHeader);
  w.string(options_.profile);
  w.string(options_.library);
  endRecord(w, len);
  appendToFile(bytes, true);
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; call close() explicitly to see I/O errors.
  }
}

void McapWriter::requireOpen(const char* what) const {
  if (!open_) {
    throw std::logic_error(std::string("McapWriter::") + what + " on closed file '" + path_ + "'");
  }
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    const std::string& data) {
  requireOpen("addSchema");
  if (name.empty()) throw std::invalid_argument("McapWriter::addSchema: empty schema name");
  if (schemas_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument("McapWriter::addSchema: more than 65535 schemas");
  }
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  schemas_.push_back({id, name, encoding, data});
  schema_written_.push_back(false);
  return id;
}

std::uint16_t McapWriter::addChannel(const std::string& topic, std::uint16_t schema_id,
                                     const std::string& message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  requireOpen("addChannel");
  if (topic.empty()) throw std::invalid_argument("McapWriter::addChannel: empty topic");
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("McapWriter::addChannel: unknown schema id " +
                                std::to_string(schema_id) + " for topic '" + topic + "'");
  }
  if (channels_.size() >= std::numeric_limits<std::uint16_t>::max()) {
    throw std::invalid_argument("McapWriter::addChannel: more than 65535 channels");
  }
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  channels_.push_back({id, schema_id, topic, message_encoding, metadata});
  channel_written_.push_back(false);
  return id;
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::vector<std::uint8_t>& data) {
  write(channel_id, sequence, log_time_ns, publish_time_ns, data.data(), data.size());
}

void McapWriter::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size) {
  requireOpen("write");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument("McapWriter::write: unknown channel id " +
                                std::to_string(channel_id));
  }
  if (data == nullptr && size > 0) {
    throw std::invalid_argument("McapWriter::write: null data with size " + std::to_string(size));
  }
  ByteWriter w(chunk_records_);
  const Channel& channel = channels_[channel_id - 1];
  // Streaming readers need the Schema and Channel before the first message that uses them.
  if (!channel_written_[channel_id - 1]) {
    if (channel.schema_id != 0 && !schema_written_[channel.schema_id - 1]) {
      const Schema& s = schemas_[channel.schema_id - 1];
      encodeSchema(w, s.id, s.name, s.encoding, s.data);
      schema_written_[channel.schema_id - 1] = true;
    }
    encodeChannel(w, channel.id, channel.schema_id, channel.topic, channel.message_encoding,
                  channel.metadata);
    channel_written_[channel_id - 1] = true;
  }

  chunk_index_[channel_id].emplace_back(log_time_ns, chunk_records_.size());
  const auto len = beginRecord(w, Opcode::kMessage);
  w.u16(channel_id);
  w.u32(sequence);
  w.u64(log_time_ns);
  w.u64(publish_time_ns);
  w.bytes(data, size);
  endRecord(w, len);

  if (!chunk_has_messages_) {
    chunk_start_time_ = chunk_end_time_ = log_time_ns;
    chunk_has_messages_ = true;
  }
  chunk_start_time_ = std::min(chunk_start_time_, log_time_ns);
  chunk_end_time_ = std::max(chunk_end_time_, log_time_ns);
  if (message_count_ == 0) message_start_time_ = message_end_time_ = log_time_ns;
  message_start_time_ = std::min(message_start_time_, log_time_ns);
  message_end_time_ = std::max(message_end_time_, log_time_ns);
  ++message_count_;
  ++channel_message_counts_[channel_id];

  if (chunk_records_.size() >= options_.chunk_size_bytes) flushChunk();
}

void McapWriter::appendToFile(const std::vector<std::uint8_t>& bytes, bool in_data_section) {
  file_.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
  if (!file_) {
    throw std::runtime_error("McapWriter: write to '" + path_ +
                             "' failed: " + std::strerror(errno));
  }
  if (in_data_section) data_crc_ = detail::crc32Update(data_crc_, bytes.data(), bytes.size());
  file_offset_ += bytes.size();
}

void McapWriter::flushChunk() {
  if (chunk_records_.empty()) return;
  ChunkIndex index{};
  index.message_start_time = chunk_start_time_;
  index.message_end_time = chunk_end_time_;
  index.chunk_start_offset = file_offset_;
  index.uncompressed_size = chunk_records_.size();

  std::vector<std::uint8_t> bytes;
  bytes.reserve(chunk_records_.size() + 64);
  ByteWriter w(bytes);
  const auto len = beginRecord(w, Opcode::kChunk);
  w.u64(chunk_start_time_);
  w.u64(chunk_end_time_);
  w.u64(chunk_records_.size());
  w.u32(detail::crc32Update(0, chunk_records_.data(), chunk_records_.size()));
  w.string("");  // compression: none
  w.u64(chunk_records_.size());
  w.bytes(chunk_records_.data(), chunk_records_.size());
  endRecord(w, len);
  index.chunk_length = bytes.size();

  for (auto& [channel_id, entries] : chunk_index_) {
    // Time order (stable on offsets) lets readers binary-search the index.
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    index.message_index_offsets[channel_id] = file_offset_ + bytes.size();
    const auto mi_len = beginRecord(w, Opcode::kMessageIndex);
    w.u16(channel_id);
    w.u32(static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, offset] : entries) {
      w.u64(time);
      w.u64(offset);
    }
    endRecord(w, mi_len);
  }
  index.message_index_length = bytes.size() - index.chunk_length;
  appendToFile(bytes, true);

  chunk_indexes_.push_back(std::move(index));
  chunk_records_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
}

void McapWriter::close() {
  if (!open_) return;
  open_ = false;  // even if an I/O error follows, the file is not written to again
  flushChunk();

  std::vector<std::uint8_t> data_end;
  ByteWriter de(data_end);
  const auto de_len = beginRecord(de, Opcode::kDataEnd);
  de.u32(data_crc_);
  endRecord(de, de_len);
  appendToFile(data_end, false);

  // Summary: groups of Schema, Channel, Statistics and ChunkIndex records, each located by a
  // SummaryOffset record so readers can jump to one group.
  const std::uint64_t summary_start = file_offset_;
  std::vector<std::uint8_t> summary;
  ByteWriter w(summary);
  struct Group {
    Opcode opcode;
    std::uint64_t start;
    std::uint64_t length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, std::size_t begin) {
    if (w.position() > begin) groups.push_back({op, summary_start + begin, w.position() - begin});
  };

  std::size_t begin = w.position();
  for (const auto& s : schemas_) encodeSchema(w, s.id, s.name, s.encoding, s.data);
  group(Opcode::kSchema, begin);

  begin = w.position();
  for (const auto& c : channels_) {
    encodeChannel(w, c.id, c.schema_id, c.topic, c.message_encoding, c.metadata);
  }
  group(Opcode::kChannel, begin);

  begin = w.position();
  const auto st_len = beginRecord(w, Opcode::kStatistics);
  w.u64(message_count_);
  w.u16(static_cast<std::uint16_t>(schemas_.size()));
  w.u32(static_cast<std::uint32_t>(channels_.size()));
  w.u32(0);  // attachment_count
  w.u32(0);  // metadata_count
  w.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
  w.u64(message_start_time_);
  w.u64(message_end_time_);
  encodeU64Map(w, channel_message_counts_);
  endRecord(w, st_len);
  group(Opcode::kStatistics, begin);

  begin = w.position();
  for (const auto& ci : chunk_indexes_) {
    const auto len = beginRecord(w, Opcode::kChunkIndex);
    w.u64(ci.message_start_time);
    w.u64(ci.message_end_time);
    w.u64(ci.chunk_start_offset);
    w.u64(ci.chunk_length);
    encodeU64Map(w, ci.message_index_offsets);
    w.u64(ci.message_index_length);
    w.string("");
    w.u64(ci.uncompressed_size);  // compressed_size == uncompressed_size (no compression)
    w.u64(ci.uncompressed_size);
    endRecord(w, len);
  }
  group(Opcode::kChunkIndex, begin);

  const std::uint64_t summary_offset_start = summary_start + w.position();
  for (const auto& g : groups) {
    const auto len = beginRecord(w, Opcode::kSummaryOffset);
    w.u8(static_cast<std::uint8_t>(g.opcode));
    w.u64(g.start);
    w.u64(g.length);
    endRecord(w, len);
  }

  // Footer; its summary_crc covers the summary, the summary offsets and the footer up to and
  // including summary_offset_start.
  // The length is written up front (not back-patched) because the CRC covers it.
  w.u8(static_cast<std::uint8_t>(Opcode::kFooter));
  w.u64(8 + 8 + 4);
  w.u64(summary_start);
  w.u64(summary_offset_start);
  w.u32(detail::crc32Update(0, summary.data(), summary.size()));
  w.bytes(detail::kMagic, sizeof(detail::kMagic));
  appendToFile(summary, false);

  file_.close();
  if (file_.fail()) {
    throw std::runtime_error("McapWriter: closing '" + path_ + "' failed: " + std::strerror(errno));
  }
}

}  // namespace orchard_nav::mcap
