// Reads an MCAP file with the official TypeScript reader (@mcap/core, @mcap/nodejs,
// @mcap/support) and prints JSON statistics for tests/service/archive. Exits non-zero
// with {"error": ...} on stderr if the file cannot be read.
//
//   node read_mcap.mjs FILE.mcap
//
// Checks: indexed read (summary, chunk and message indexes, chunk and summary CRCs), a
// per-topic read through the message indexes, a full stream read with CRC validation,
// and the data-section CRC recomputed over the bytes before DataEnd.
import { createHash } from "node:crypto";
import { open, readFile } from "node:fs/promises";
import { crc32 } from "node:zlib";

import { McapIndexedReader, McapStreamReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { loadDecompressHandlers } from "@mcap/support";

const path = process.argv[2];
if (!path) {
  console.error(JSON.stringify({ error: "usage: node read_mcap.mjs FILE.mcap" }));
  process.exit(2);
}

function channelEntry() {
  return { count: 0, first: null, last: null, monotonic: true, publishEqualsLog: true, jsonErrors: 0, sha256: createHash("sha256") };
}

async function main() {
  const decompressHandlers = await loadDecompressHandlers();
  const handle = await open(path, "r");
  const out = {};
  try {
    const reader = await McapIndexedReader.Initialize({ readable: new FileHandleReadable(handle), decompressHandlers });
    out.header = { profile: reader.header.profile, library: reader.header.library };
    const st = reader.statistics;
    out.statistics = st && {
      messageCount: st.messageCount.toString(),
      schemaCount: st.schemaCount,
      channelCount: st.channelCount,
      metadataCount: st.metadataCount,
      chunkCount: st.chunkCount,
      messageStartTime: st.messageStartTime.toString(),
      messageEndTime: st.messageEndTime.toString(),
      channelMessageCounts: Object.fromEntries([...st.channelMessageCounts].map(([id, n]) => [id, n.toString()])),
    };
    out.chunkIndexes = reader.chunkIndexes.length;
    out.chunkCompressions = [...new Set(reader.chunkIndexes.map((c) => c.compression))];
    out.chunksWithMessageIndexes = reader.chunkIndexes.filter((c) => c.messageIndexOffsets.size > 0).length;
    out.schemas = Object.fromEntries([...reader.schemasById].map(([id, s]) => [id, { name: s.name, encoding: s.encoding }]));
    out.channels = Object.fromEntries(
      [...reader.channelsById].map(([id, c]) => [id, { topic: c.topic, schemaId: c.schemaId, messageEncoding: c.messageEncoding }]),
    );
    out.metadata = [];
    for await (const m of reader.readMetadata()) {
      out.metadata.push({ name: m.name, keys: [...m.metadata.keys()].sort() });
    }

    // Everything, in log-time order, through the chunk indexes.
    const byChannel = new Map();
    let prev = -1n;
    let globalOrder = true;
    const events = [];
    const decoder = new TextDecoder();
    for await (const msg of reader.readMessages({ validateCrcs: true })) {
      let e = byChannel.get(msg.channelId);
      if (!e) byChannel.set(msg.channelId, (e = channelEntry()));
      if (e.last !== null && msg.logTime < e.last) e.monotonic = false;
      if (msg.logTime < prev) globalOrder = false;
      if (msg.publishTime !== msg.logTime) e.publishEqualsLog = false;
      prev = msg.logTime;
      if (e.first === null) e.first = msg.logTime;
      e.last = msg.logTime;
      e.count += 1;
      e.sha256.update(msg.data);
      let parsed;
      try {
        parsed = JSON.parse(decoder.decode(msg.data));
      } catch {
        e.jsonErrors += 1;
      }
      if (parsed && reader.channelsById.get(msg.channelId).topic === "/events") {
        events.push({ logTime: msg.logTime.toString(), level: parsed.level, message: parsed.message });
      }
    }
    out.globalOrder = globalOrder;
    out.events = events;
    out.perChannel = {};
    for (const [id, e] of byChannel) {
      out.perChannel[reader.channelsById.get(id).topic] = {
        count: e.count,
        first: e.first.toString(),
        last: e.last.toString(),
        monotonic: e.monotonic,
        publishEqualsLog: e.publishEqualsLog,
        jsonErrors: e.jsonErrors,
        sha256: e.sha256.digest("hex"),
      };
    }

    // One topic at a time: the reader selects messages through the message indexes.
    out.perTopicRead = {};
    for (const c of reader.channelsById.values()) {
      let n = 0;
      for await (const _ of reader.readMessages({ topics: [c.topic] })) n += 1;
      out.perTopicRead[c.topic] = n;
    }
    out.dataEndOffset = reader.dataEndOffset.toString();
    out.dataSectionCrc = reader.dataSectionCrc ?? 0;
  } finally {
    await handle.close();
  }

  // The whole file as a stream, CRCs validated, and the data-section CRC recomputed.
  const bytes = await readFile(path);
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const recordCounts = {};
  let record;
  while ((record = stream.nextRecord())) recordCounts[record.type] = (recordCounts[record.type] ?? 0) + 1;
  out.stream = { done: stream.done(), bytesRemaining: stream.bytesRemaining(), recordCounts };
  out.dataSectionCrcComputed = crc32(bytes.subarray(0, Number(out.dataEndOffset))) >>> 0;
  console.log(JSON.stringify(out));
}

main().catch((err) => {
  console.error(JSON.stringify({ error: String(err?.stack ?? err) }));
  process.exit(1);
});
