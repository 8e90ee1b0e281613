#!/usr/bin/env node
// Independent reader of Helmsman recordings: reads an MCAP file with @mcap/core (the
// indexed reader through the summary, and the stream reader over every record with CRC
// checks), decodes every message with @foxglove/omgidl-serialization from the schema
// inside the file, and prints one JSON object: header, statistics, schemas, channels with
// counts, chunk compressions, and the decoded messages.
// usage: node read_mcap.js FILE [--limit N]   (N messages per channel in the output)
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("@foxglove/wasm-lz4");

function usage(message) {
  process.stderr.write(`read_mcap: ${message}\nusage: node read_mcap.js FILE [--limit N]\n`);
  process.exit(2);
}

function args() {
  const argv = process.argv.slice(2);
  if (argv.length < 1 || argv[0] === "--help") usage("expected a file");
  let limit = Infinity;
  const i = argv.indexOf("--limit");
  if (i >= 0) {
    limit = Number(argv[i + 1]);
    if (!Number.isInteger(limit) || limit < 0) usage("--limit takes a whole number");
  }
  return { file: argv[0], limit };
}

// JSON without losing 64-bit integers (as strings) or typed arrays (as plain arrays).
function plain(value) {
  if (typeof value === "bigint") return value.toString();
  if (ArrayBuffer.isView(value)) return Array.from(value, plain);
  if (Array.isArray(value)) return value.map(plain);
  if (value && typeof value === "object") {
    return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, plain(v)]));
  }
  return value;
}

const decompressHandlers = {
  zstd: (data, size) => zstd.decompress(data, Number(size)),
  lz4: (data, size) => lz4(data, Number(size)),
};

// Every record in file order, CRCs checked (chunks, data section).
function streamRead(bytes) {
  const reader = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  reader.append(bytes);
  let messages = 0;
  let footer = false;
  for (let record; (record = reader.nextRecord()); ) {
    if (record.type === "Message") messages += 1;
    if (record.type === "Footer") footer = true;
  }
  if (!reader.done() || !footer) throw new Error("stream reader: the file does not end with a footer");
  return { messages };
}

async function indexedRead(bytes, limit) {
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const decoders = new Map();
  const channels = [];
  for (const [id, channel] of reader.channelsById) {
    const schema = reader.schemasById.get(channel.schemaId);
    if (!schema) throw new Error(`channel ${channel.topic} has no schema`);
    if (schema.encoding !== "omgidl") throw new Error(`schema ${schema.name}: ${schema.encoding}`);
    const text = new TextDecoder().decode(schema.data);
    decoders.set(id, new MessageReader(schema.name, parseIDL(text)));
    channels.push({ id, topic: channel.topic, messageEncoding: channel.messageEncoding,
                    schemaName: schema.name, schemaEncoding: schema.encoding, count: 0 });
  }
  const byId = new Map(channels.map((c) => [c.id, c]));
  const messages = [];
  for await (const m of reader.readMessages()) {
    const channel = byId.get(m.channelId);
    channel.count += 1;
    const value = decoders.get(m.channelId).readMessage(m.data);
    if (channel.count <= limit) {
      messages.push({ topic: channel.topic, sequence: m.sequence, logTime: m.logTime.toString(),
                      publishTime: m.publishTime.toString(), value: plain(value) });
    }
  }
  const compressions = [...new Set(reader.chunkIndexes.map((c) => c.compression))];
  return {
    header: reader.header,
    statistics: plain(reader.statistics),
    schemas: [...reader.schemasById.values()].map((s) => ({ id: s.id, name: s.name, encoding: s.encoding })),
    channels,
    chunks: reader.chunkIndexes.length,
    compressions,
    messages,
  };
}

async function main() {
  const { file, limit } = args();
  let bytes;
  try {
    bytes = fs.readFileSync(file);
  } catch (e) {
    usage(`cannot read ${file}: ${e.message}`);
  }
  await zstd.isLoaded;
  await lz4.isLoaded;
  const stream = streamRead(bytes);
  const indexed = await indexedRead(bytes, limit);
  indexed.streamMessages = stream.messages;
  process.stdout.write(JSON.stringify(indexed) + "\n");
}

main().catch((e) => {
  process.stderr.write(`read_mcap: ${e.message}\n`);
  process.exit(1);
});
