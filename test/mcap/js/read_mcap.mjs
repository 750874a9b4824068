// Reads an MCAP file with the official TypeScript reader (@mcap/core) twice - once through the
// summary and indexes (McapIndexedReader), once record by record (McapStreamReader) - and prints
// one JSON document so a C++ test can compare what it wrote with what a real reader sees.
//
// Usage: node read_mcap.mjs FILE.mcap
// Output: {"indexed": View, "stream": View} where
//   View = {header, schemas: [...], channels: [...], messages: [...], statistics, chunkCount}
// 64-bit integers (times, counts) are printed as decimal strings; message data as lowercase hex.
import { open } from "node:fs/promises";
import { McapIndexedReader, McapStreamReader } from "@mcap/core";

const hex = (bytes) => Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength).toString("hex");
const text = (bytes) => Buffer.from(bytes.buffer, bytes.byteOffset, bytes.byteLength).toString("utf8");

const schemaJson = (s) => ({ id: s.id, name: s.name, encoding: s.encoding, data: text(s.data) });
const channelJson = (c) => ({
  id: c.id,
  schemaId: c.schemaId,
  topic: c.topic,
  messageEncoding: c.messageEncoding,
  metadata: Object.fromEntries(c.metadata),
});
const messageJson = (m, topicOf) => ({
  channelId: m.channelId,
  topic: topicOf(m.channelId),
  sequence: m.sequence,
  logTime: m.logTime.toString(),
  publishTime: m.publishTime.toString(),
  length: m.data.byteLength,
  data: hex(m.data),
});
const statisticsJson = (s) =>
  s === undefined
    ? null
    : {
        messageCount: s.messageCount.toString(),
        schemaCount: s.schemaCount,
        channelCount: s.channelCount,
        chunkCount: s.chunkCount,
        messageStartTime: s.messageStartTime.toString(),
        messageEndTime: s.messageEndTime.toString(),
        channelMessageCounts: Object.fromEntries(
          [...s.channelMessageCounts].map(([k, v]) => [k, v.toString()]),
        ),
      };

async function readIndexed(handle) {
  const readable = {
    size: async () => BigInt((await handle.stat()).size),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, Number(length), Number(offset));
      if (bytesRead !== Number(length)) throw new Error(`short read at ${offset}`);
      return buffer;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const topicOf = (id) => reader.channelsById.get(id)?.topic ?? null;
  const messages = [];
  for await (const m of reader.readMessages({ validateCrcs: true })) messages.push(messageJson(m, topicOf));
  return {
    header: { profile: reader.header.profile, library: reader.header.library },
    schemas: [...reader.schemasById.values()].map(schemaJson),
    channels: [...reader.channelsById.values()].map(channelJson),
    messages,
    statistics: statisticsJson(reader.statistics),
    chunkCount: reader.chunkIndexes.length,
  };
}

async function readStream(handle) {
  const reader = new McapStreamReader({ validateCrcs: true });
  reader.append(new Uint8Array(await handle.readFile()));
  const view = { header: null, schemas: [], channels: [], messages: [], statistics: null, chunkCount: 0 };
  const topics = new Map();
  const seenSchemas = new Set();
  const seenChannels = new Set();
  for (let r; (r = reader.nextRecord()); ) {
    switch (r.type) {
      case "Header":
        view.header = { profile: r.profile, library: r.library };
        break;
      case "Schema": // repeated in the summary: keep the first copy
        if (!seenSchemas.has(r.id)) view.schemas.push(schemaJson(r));
        seenSchemas.add(r.id);
        break;
      case "Channel":
        if (!seenChannels.has(r.id)) view.channels.push(channelJson(r));
        seenChannels.add(r.id);
        topics.set(r.id, r.topic);
        break;
      case "Message":
        view.messages.push(messageJson(r, (id) => topics.get(id) ?? null));
        break;
      case "Statistics":
        view.statistics = statisticsJson(r);
        break;
      case "ChunkIndex":
        view.chunkCount += 1;
        break;
      default:
        break;
    }
  }
  if (!reader.done()) throw new Error("stream reader did not reach the closing magic");
  return view;
}

const path = process.argv[2];
if (!path) {
  console.error("usage: node read_mcap.mjs FILE.mcap");
  process.exit(2);
}
const handle = await open(path, "r");
try {
  const indexed = await readIndexed(handle);
  const stream = await readStream(handle);
  process.stdout.write(JSON.stringify({ indexed, stream }) + "\n");
} finally {
  await handle.close();
}
