// A Foxglove WebSocket client, made of Foxglove's own packages (@foxglove/ws-protocol's
// FoxgloveClient over the `ws` package), checking a live `vpf bridge`:
//
//   node check_bridge.mjs ws://HOST:PORT --topic T [--topic T]... [--count N] [--timeout-s S]
//   node check_bridge.mjs ws://HOST:PORT --probe-errors
//   node check_bridge.mjs ws://HOST:PORT --topic T --stall-s S
//
// The first form subscribes to each topic as soon as it is advertised, decodes every
// message against its advertised schema as Foxglove does (OMG IDL by
// @foxglove/omgidl-parser, CDR by @foxglove/omgidl-serialization), and exits 0 once each
// topic gave N messages. It prints "topic T schema S: n messages decoded" per topic and
// "first T: JSON" (byte arrays as {"length": n, "sum": s}). Exit 1: timeout or a message
// that does not decode. The second form checks that the server refuses a client without
// the subprotocol and answers bad requests with error statuses, and stays usable. The third
// subscribes to T and then stops reading its socket for S seconds (a client on a slow link),
// prints "stalled", and exits 0.
import wsProtocol from "@foxglove/ws-protocol";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { WebSocket } from "ws";
import { summarised } from "./summarised.mjs";

const { FoxgloveClient } = wsProtocol;  // a CommonJS package: no named ES exports

function usage(message) {
  console.error(`check_bridge: ${message}`);
  console.error("usage: node check_bridge.mjs ws://HOST:PORT (--topic T [--count N] [--timeout-s S] | --probe-errors)");
  process.exit(2);
}

function parseArgs(argv) {
  const args = { url: undefined, topics: [], count: 10, timeoutS: 30, probeErrors: false, stallS: 0 };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const value = () => {
      if (argv[i + 1] === undefined) usage(`${a} needs a value`);
      return argv[++i];
    };
    if (a === "--topic") args.topics.push(value());
    else if (a === "--count") args.count = Number(value());
    else if (a === "--timeout-s") args.timeoutS = Number(value());
    else if (a === "--probe-errors") args.probeErrors = true;
    else if (a === "--stall-s") args.stallS = Number(value());
    else if (a.startsWith("--")) usage(`unknown option ${a}`);
    else if (args.url === undefined) args.url = a;
    else usage(`unexpected argument ${a}`);
  }
  if (args.url === undefined) usage("no URL given");
  if (!args.probeErrors && args.topics.length === 0) usage("no --topic given");
  if (!(args.count > 0) || !(args.timeoutS > 0)) usage("--count and --timeout-s must be > 0");
  return args;
}

function fail(message) {
  console.error(`check_bridge: ${message}`);
  process.exit(1);
}

function receive(args) {
  const ws = new WebSocket(args.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  const wanted = new Map(args.topics.map((t) => [t, { count: 0, schema: undefined, reader: undefined }]));
  const topicOfSubscription = new Map();
  const timer = setTimeout(() => {
    const got = [...wanted].map(([t, w]) => `${t}: ${w.count}`).join(", ");
    fail(`timed out after ${args.timeoutS} s; messages so far: ${got}`);
  }, args.timeoutS * 1000);

  client.on("error", (error) => fail(`connection error: ${error?.message ?? error}`));
  client.on("serverInfo", (info) => console.log(`server ${info.name}, subprotocol ${ws.protocol}`));
  client.on("status", (status) => console.log(`status level ${status.level}: ${status.message}`));
  client.on("advertise", (channels) => {
    for (const channel of channels) {
      const w = wanted.get(channel.topic);
      if (w === undefined || w.reader !== undefined) continue;
      if (channel.encoding !== "cdr" || channel.schemaEncoding !== "omgidl") {
        fail(`${channel.topic}: encoding ${channel.encoding}, schema encoding ${channel.schemaEncoding}`);
      }
      w.schema = channel.schemaName;
      w.reader = new MessageReader(channel.schemaName, parseIDL(channel.schema));
      topicOfSubscription.set(client.subscribe(channel.id), channel.topic);
      if (args.stallS > 0) stall(ws, args.stallS);
    }
  });
  client.on("message", ({ subscriptionId, data }) => {
    const topic = topicOfSubscription.get(subscriptionId);
    if (topic === undefined) fail(`a message for subscription ${subscriptionId}, which this client never made`);
    const w = wanted.get(topic);
    let decoded;
    try {
      decoded = w.reader.readMessage(data);
    } catch (error) {
      fail(`${topic}: a message does not decode as ${w.schema}: ${error.message}`);
    }
    if (w.count === 0) console.log(`first ${topic}: ${summarised(decoded)}`);
    ++w.count;
    if ([...wanted.values()].every((x) => x.count >= args.count)) {
      clearTimeout(timer);
      for (const [t, x] of wanted) console.log(`topic ${t} schema ${x.schema}: ${x.count} messages decoded`);
      client.close();
      process.exit(0);
    }
  });
}

// Stops reading the socket (the server's writes back up to its queue), then leaves.
function stall(ws, seconds) {
  ws._socket.pause();  // the `ws` package's TCP socket: nothing more is read from it
  console.log("stalled");
  setTimeout(() => process.exit(0), seconds * 1000);
}

// A client that does not offer the subprotocol is refused; bad requests get error statuses
// and the connection stays open (a good request afterwards is still answered).
function probeErrors(args) {
  const timer = setTimeout(() => fail("probe timed out"), args.timeoutS * 1000);
  const plain = new WebSocket(args.url);
  plain.on("open", () => fail("the server accepted a client without the foxglove.websocket.v1 subprotocol"));
  plain.on("unexpected-response", (request, response) => {
    console.log(`without the subprotocol: HTTP ${response.statusCode}`);
    const ws = new WebSocket(args.url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    const errors = [];
    ws.on("message", (data, isBinary) => {
      if (isBinary) return;
      const message = JSON.parse(data.toString());
      if (message.op === "serverInfo") {
        ws.send("not json");
        ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 1, channelId: 999999 }] }));
        ws.send(JSON.stringify({ op: "subscribe", subscriptions: "x" }));
        ws.send(JSON.stringify({ op: "getParameters", parameterNames: [] }));
      } else if (message.op === "status") {
        console.log(`status level ${message.level}: ${message.message}`);
        errors.push(message);
        if (errors.length === 4) {
          clearTimeout(timer);
          ws.close();
          const levels = errors.map((e) => e.level).join(",");
          if (levels !== "2,2,2,1") fail(`status levels ${levels}, expected 2,2,2,1`);
          process.exit(0);
        }
      }
    });
    ws.on("error", (error) => fail(`connection error: ${error.message}`));
  });
  plain.on("error", () => {});
}

const args = parseArgs(process.argv.slice(2));
if (args.probeErrors) probeErrors(args);
else receive(args);
