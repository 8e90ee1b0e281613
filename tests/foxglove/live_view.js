#!/usr/bin/env node
// Independent Foxglove WebSocket client for helmsman-bridge: connects with
// @foxglove/ws-protocol's FoxgloveClient (the `ws` package as the WebSocket), waits for the
// advertisement, subscribes to the given topics, decodes every message with
// @foxglove/omgidl-serialization from the advertised schema, and prints one JSON object:
// serverInfo, channels, statuses and the decoded messages. With --probe it first sends bad
// input (malformed JSON, an unknown op, a subscription to an unknown channel, a binary frame)
// and records the statuses the server answers with.
// usage: node live_view.js URL TOPIC[,TOPIC...] [--count N] [--timeout S] [--probe]
"use strict";
const WebSocket = require("ws");
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageReader } = require("@foxglove/omgidl-serialization");

function usage(message) {
  process.stderr.write(`live_view: ${message}\n` +
    "usage: node live_view.js URL TOPIC[,TOPIC...] [--count N] [--timeout S] [--probe]\n");
  process.exit(2);
}

function args() {
  const argv = process.argv.slice(2);
  if (argv.length < 2) usage("expected a URL and topics");
  const option = (name, fallback) => {
    const i = argv.indexOf(name);
    if (i < 0) return fallback;
    const v = Number(argv[i + 1]);
    if (!(v > 0)) usage(`${name} takes a positive number`);
    return v;
  };
  return { url: argv[0], topics: argv[1].split(","), count: option("--count", 3),
           timeout: option("--timeout", 30), probe: argv.includes("--probe") };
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

function main() {
  const { url, topics, count, timeout, probe } = args();
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const out = { protocol: null, serverInfo: null, channels: [], statuses: [], messages: [] };
  const bySubscription = new Map();  // subscription id -> { topic, reader, received }
  const finish = (code, why) => {
    if (why) process.stderr.write(`live_view: ${why}\n`);
    process.stdout.write(JSON.stringify(out) + "\n");
    client.close();
    process.exit(code);
  };
  const timer = setTimeout(() => finish(1, `timed out after ${timeout} s`), timeout * 1000);
  const done = () => [...bySubscription.values()].every((s) => s.received >= count);

  client.on("open", () => { out.protocol = ws.protocol; });
  client.on("error", (e) => finish(1, `error: ${e.message}`));
  client.on("close", () => finish(1, "the server closed the connection"));
  client.on("serverInfo", (info) => { out.serverInfo = info; });
  client.on("status", (s) => { out.statuses.push(s); });
  client.on("advertise", (channels) => {
    out.channels.push(...channels.map((c) => ({ ...c, schema: `${c.schema.length} characters` })));
    process.stderr.write(`live_view: ${channels.length} channels advertised\n`);
    if (probe) {
      ws.send("{not json");
      ws.send(JSON.stringify({ op: "fly" }));
      ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 900, channelId: 65000 }] }));
      ws.send(Buffer.from([0x01, 0x02, 0x03]));
    }
    for (const topic of topics) {
      const c = channels.find((ch) => ch.topic === topic);
      if (!c) return finish(1, `${topic} is not advertised`);
      if (c.encoding !== "cdr" || c.schemaEncoding !== "omgidl") {
        return finish(1, `${topic}: ${c.encoding}/${c.schemaEncoding}`);
      }
      const reader = new MessageReader(c.schemaName, parseIDL(c.schema));
      bySubscription.set(client.subscribe(c.id), { topic, reader, received: 0 });
    }
  });
  client.on("message", ({ subscriptionId, timestamp, data }) => {
    const s = bySubscription.get(subscriptionId);
    if (!s) return finish(1, `a message for unknown subscription ${subscriptionId}`);
    s.received += 1;
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    out.messages.push({ topic: s.topic, subscriptionId, timestamp: timestamp.toString(),
                        value: plain(s.reader.readMessage(bytes)) });
    if (done()) {
      clearTimeout(timer);
      finish(0);
    }
  });
}

main();
