// Independent check of an MCAP file with the format's reference TypeScript reader
// (@mcap/core McapIndexedReader): reads the summary (summary CRC checked), then every
// message through the chunk and message indexes with chunk CRC validation on.
//
//   node check_mcap.mjs FILE --expect-messages N --expect-channels C --expect-schemas S
//
// Exits 0 only when the file reads cleanly and every given count matches; otherwise
// prints what differed (or the reader's error) and exits 1. Usage errors exit 2.
import { open } from "node:fs/promises";
import { McapIndexedReader } from "@mcap/core";
import { decompress as zstdDecompress } from "fzstd";
import lz4 from "lz4js";

function usage(message) {
  console.error(`check_mcap: ${message}`);
  console.error(
    "usage: node check_mcap.mjs FILE [--expect-messages N] [--expect-channels C] [--expect-schemas S]",
  );
  process.exit(2);
}

function parseArgs(argv) {
  const args = { file: undefined, expect: {} };
  const flags = {
    "--expect-messages": "messages",
    "--expect-channels": "channels",
    "--expect-schemas": "schemas",
  };
  for (let i = 0; i < argv.length; ++i) {
    const name = flags[argv[i]];
    if (name !== undefined) {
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

// IReadable over a file handle: the reader asks for byte ranges, as it would over HTTP.
function fileReadable(handle, sizeBytes) {
  return {
    size: async () => BigInt(sizeBytes),
    read: async (offset, length) => {
      const buffer = new Uint8Array(Number(length));
      const { bytesRead } = await handle.read(buffer, 0, buffer.length, Number(offset));
      if (bytesRead !== buffer.length) {
        throw new Error(`short read at offset ${offset}: ${bytesRead} of ${length} bytes`);
      }
      return buffer;
    },
  };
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
    const { size } = await handle.stat();
    const reader = await McapIndexedReader.Initialize({
      readable: fileReadable(handle, size),
      decompressHandlers,
    });
    let messages = 0;
    let previousLogTime = -1n;
    for await (const message of reader.readMessages({ validateCrcs: true })) {
      if (!reader.channelsById.has(message.channelId)) {
        throw new Error(`message on unknown channel ${message.channelId}`);
      }
      if (message.logTime < previousLogTime) throw new Error("messages out of log-time order");
      previousLogTime = message.logTime;
      ++messages;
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
