// Independent check of an MCAP file with the format's reference TypeScript reader
// (@mcap/core McapIndexedReader over @mcap/nodejs's file reader): reads the summary
// (summary CRC checked), then every message through the chunk and message indexes with
// chunk CRC validation on, and decodes every message of every channel against its schema
// the way Foxglove does: OMG IDL schemas parsed by @foxglove/omgidl-parser, CDR messages
// read by @foxglove/omgidl-serialization.
//
//   node check_mcap.mjs FILE [--expect-messages N] [--expect-channels C] [--expect-schemas S]
//                            [--first-json TOPIC]... [--no-decode]
//
// --no-decode checks the container alone (for files of synthetic payloads).
// Prints one line per channel (topic, schema, messages decoded). --first-json prints the
// first decoded message of TOPIC as one line "first TOPIC: JSON" (a byte array as
// {"length": n, "sum": s}), for tests to compare with what was recorded.
// Exits 0 only when the file reads cleanly, every message decodes and every given count
// matches; otherwise prints what differed (or the reader's error) and exits 1. Usage errors exit 2.
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { FileHandleReadable } from "@mcap/nodejs";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";
import { summarised } from "./summarised.mjs";

function usage(message) {
  console.error(`check_mcap: ${message}`);
  console.error(
    "usage: node check_mcap.mjs FILE [--expect-messages N] [--expect-channels C] [--expect-schemas S] [--first-json TOPIC] [--no-decode]",
  );
  process.exit(2);
}

function parseArgs(argv) {
  const args = { file: undefined, expect: {}, firstJson: new Set(), decode: true };
  const flags = {
    "--expect-messages": "messages",
    "--expect-channels": "channels",
    "--expect-schemas": "schemas",
  };
  for (let i = 0; i < argv.length; ++i) {
    const name = flags[argv[i]];
    if (argv[i] === "--no-decode") {
      args.decode = false;
    } else if (argv[i] === "--first-json") {
      const topic = argv[++i];
      if (topic === undefined) usage("--first-json needs a topic");
      args.firstJson.add(topic);
    } else if (name !== undefined) {
      const value = argv[++i];
      if (value === undefined || !/^\d+$/.test(value)) usage(`${argv[i - 1]} needs a count`);
      args.expect[name] = Number(value);
    } else if (argv[i].startsWith("--")) {
      usage(`unknown option ${argv[i]}`);
    } else if (args.file === undefined) {
      args.file = argv[i];
    } else {
      usage(`unexpected argument ${argv[i]}`);
    }
  }
  if (args.file === undefined) usage("no file given");
  return args;
}

// A decoder per channel, from its schema: "omgidl" schemas (OMG IDL text) with "cdr"
// messages, as Foxglove reads them. Another encoding is an error: vpf writes no other.
function channelDecoder(channel, schema) {
  if (schema === undefined) throw new Error(`channel ${channel.topic} has no schema`);
  if (schema.encoding !== "omgidl" || channel.messageEncoding !== "cdr") {
    throw new Error(`channel ${channel.topic}: schema encoding ${schema.encoding}, message encoding ` +
      `${channel.messageEncoding}; expected omgidl and cdr`);
  }
  let definitions;
  try {
    definitions = parseIDL(new TextDecoder().decode(schema.data));
  } catch (error) {
    throw new Error(`schema ${schema.name} of channel ${channel.topic} is not valid OMG IDL: ${error.message}`);
  }
  return new MessageReader(schema.name, definitions);
}

const decompressHandlers = {
  zstd: (data, size) => {
    const out = zstdDecompress(data, new Uint8Array(Number(size)));
    if (out.length !== Number(size)) throw new Error(`zstd chunk gave ${out.length} bytes, not ${size}`);
    return out;
  },
  lz4: (data, size) => {
    const out = new Uint8Array(Number(size));
    const n = lz4.decompressFrame(data, out);
    if (n !== Number(size)) throw new Error(`lz4 chunk gave ${n} bytes, not ${size}`);
    return out;
  },
};

async function main() {
  const args = parseArgs(process.argv.slice(2));
  const handle = await open(args.file, "r");
  try {
    const reader = await McapIndexedReader.Initialize({
      readable: new FileHandleReadable(handle),
      decompressHandlers,
    });
    const decoders = new Map();
    if (args.decode) {
      for (const [id, channel] of reader.channelsById) {
        decoders.set(id, channelDecoder(channel, reader.schemasById.get(channel.schemaId)));
      }
    }
    const decodedPerChannel = new Map();
    let messages = 0;
    let previousLogTime = -1n;
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      const channel = reader.channelsById.get(message.channelId);
      if (channel === undefined) throw new Error(`message on unknown channel ${message.channelId}`);
      if (message.logTime < previousLogTime) throw new Error("messages out of log-time order");
      previousLogTime = message.logTime;
      let decoded;
      try {
        if (args.decode) decoded = decoders.get(message.channelId).readMessage(message.data);
      } catch (error) {
        throw new Error(`${channel.topic} message ${message.sequence} at log time ${message.logTime} does not ` +
          `decode as ${reader.schemasById.get(channel.schemaId).name}: ${error.message}`);
      }
      const count = decodedPerChannel.get(message.channelId) ?? 0;
      if (count === 0 && args.firstJson.has(channel.topic)) console.log(`first ${channel.topic}: ${summarised(decoded)}`);
      decodedPerChannel.set(message.channelId, count + 1);
      ++messages;
    }
    for (const [id, channel] of reader.channelsById) {
      const schema = reader.schemasById.get(channel.schemaId);
      const verb = args.decode ? "decoded" : "read";
      console.log(`channel ${channel.topic} schema ${schema?.name ?? "(none)"}: ${decodedPerChannel.get(id) ?? 0} messages ${verb}`);
    }
    const found = {
      messages,
      channels: reader.channelsById.size,
      schemas: reader.schemasById.size,
    };
    const stats = reader.statistics;
    if (stats !== undefined && stats.messageCount !== BigInt(messages)) {
      throw new Error(`Statistics says ${stats.messageCount} messages, the chunks hold ${messages}`);
    }
    const wrong = Object.entries(args.expect).filter(([k, v]) => found[k] !== v);
    const summary = `${args.file}: ${found.messages} messages, ${found.channels} channels, ` +
      `${found.schemas} schemas, ${reader.chunkIndexes.length} chunks`;
    if (wrong.length > 0) {
      console.error(`${summary}; expected ${wrong.map(([k, v]) => `${v} ${k}`).join(", ")}`);
      process.exit(1);
    }
    console.log(`${summary}: OK`);
  } finally {
    await handle.close();
  }
}

main().catch((error) => {
  console.error(`check_mcap: ${process.argv[2]}: ${error.message}`);
  process.exit(1);
});
