// A small, dependency-light MCAP writer (https://mcap.dev/spec, major version 0) for recording
// ROS 2 traffic in files that `ros2 bag`, Foxglove and the official MCAP readers open.
//
// Layout written:
//   Magic Header
//   { Chunk(Schema* Channel* Message+) MessageIndex* }*          <- data section
//   DataEnd(data_section_crc)
//   Schema* Channel* Statistics ChunkIndex*                      <- summary section
//   SummaryOffset*                                               <- summary offset section
//   Footer(summary_start, summary_offset_start, summary_crc) Magic
//
// Chunks are uncompressed (compression ""), carry the CRC32 of their records, and are followed
// by one MessageIndex per channel, so both streaming and indexed readers work. A Schema and a
// Channel record are written into the data section just before the first message on that
// channel (as the reference writers do); every Schema and Channel is repeated in the summary.
#pragma once

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace orchard_nav::mcap {

/// Options of McapWriter.
struct McapWriterOptions {
  /// Uncompressed size in bytes at which the open chunk is closed and written (default 1 MiB).
  /// A chunk may exceed it by one message. Valid range: [1, 2^31].
  std::size_t chunk_size_bytes = 1u << 20;
  /// Header.profile; "ros2" tells readers the schemas are ROS 2 .msg text and payloads CDR.
  std::string profile = "ros2";
  /// Header.library: free text naming the writer.
  std::string library = "orchard_nav";

  /// @throws std::invalid_argument naming the field when a value is out of range.
  void validate() const;
};

/// Message encodings and schema encodings of the ROS 2 profile (MCAP spec, "Well-known
/// profiles" / "ros2").
inline constexpr const char* kRos2SchemaEncoding = "ros2msg";
inline constexpr const char* kCdrMessageEncoding = "cdr";
/// Channel metadata key rosbag2 reads the publishers' QoS from (a YAML list, may be empty).
inline constexpr const char* kOfferedQosProfilesKey = "offered_qos_profiles";

/// Writes one MCAP file. Not thread-safe: serialise calls from several threads yourself.
///
/// Usage:
///   McapWriter w("run.mcap");
///   auto s = w.addSchema("geometry_msgs/msg/Twist", "ros2msg", definition_text);
///   auto c = w.addChannel("/cmd_vel", s, "cdr", {{"offered_qos_profiles", ""}});
///   w.write(c, seq, log_ns, pub_ns, cdr_bytes);
///   w.close();   // also done by the destructor, which swallows errors
class McapWriter {
 public:
  /// Creates (truncates) `path` and writes the magic and the Header.
  /// @throws std::runtime_error containing the path when the file cannot be opened or written.
  /// @throws std::invalid_argument when `options` are invalid.
  explicit McapWriter(const std::string& path, McapWriterOptions options = {});
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Registers a schema; returns its id (1, 2, ...; 0 is reserved by the spec for "no schema").
  /// `data` is the schema text or bytes (for ros2msg: the concatenated .msg definitions).
  /// @throws std::invalid_argument when `name` is empty; std::logic_error after close().
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          const std::string& data);

  /// Registers a channel (topic); returns its id (1, 2, ...).
  /// @pre schema_id is 0 (schemaless) or an id returned by addSchema().
  /// @throws std::invalid_argument for an empty topic or an unknown schema id;
  ///         std::logic_error after close().
  std::uint16_t addChannel(const std::string& topic, std::uint16_t schema_id,
                           const std::string& message_encoding,
                           const std::map<std::string, std::string>& metadata = {});

  /// Appends one message. Times are nanoseconds (log time: when recorded; publish time: when
  /// sent). Messages need not be in time order; readers order them by the indexes.
  /// @throws std::invalid_argument for an unknown channel id or a null `data` with size > 0;
  ///         std::logic_error after close(); std::runtime_error on an I/O error.
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::uint8_t* data, std::size_t size);
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
             std::uint64_t publish_time_ns, const std::vector<std::uint8_t>& data);

  /// Writes the last chunk, DataEnd, the summary, the summary offsets, the Footer and the
  /// closing magic, then closes the file. Idempotent.
  /// @throws std::runtime_error containing the path on an I/O error.
  void close();

  bool isOpen() const { return open_; }
  const std::string& path() const { return path_; }
  std::uint64_t messageCount() const { return message_count_; }
  std::uint32_t chunkCount() const { return static_cast<std::uint32_t>(chunk_indexes_.size()); }

 private:
  struct Schema {
    std::uint16_t id;
    std::string name;
    std::string encoding;
    std::string data;
  };
  struct Channel {
    std::uint16_t id;
    std::uint16_t schema_id;
    std::string topic;
    std::string message_encoding;
    std::map<std::string, std::string> metadata;
  };
  struct ChunkIndex {
    std::uint64_t message_start_time;
    std::uint64_t message_end_time;
    std::uint64_t chunk_start_offset;
    std::uint64_t chunk_length;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length;
    std::uint64_t uncompressed_size;
  };

  void requireOpen(const char* what) const;
  void appendToFile(const std::vector<std::uint8_t>& bytes, bool in_data_section);
  void flushChunk();

  std::string path_;
  McapWriterOptions options_;
  std::ofstream file_;
  bool open_ = false;
  std::uint64_t file_offset_ = 0;
  std::uint32_t data_crc_ = 0;  // running zlib CRC32 of the data section so far

  std::vector<Schema> schemas_;    // index = id - 1
  std::vector<Channel> channels_;  // index = id - 1
  std::vector<bool> schema_written_;
  std::vector<bool> channel_written_;

  // Open chunk: its records, per-channel (log time, offset in records) and time span.
  std::vector<std::uint8_t> chunk_records_;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;

  std::vector<ChunkIndex> chunk_indexes_;
  std::uint64_t message_count_ = 0;
  std::uint64_t message_start_time_ = 0;
  std::uint64_t message_end_time_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts_;
};

}  // namespace orchard_nav::mcap
