// Client side of the bridge protocol test: the official @foxglove/ws-protocol client over `ws`,
// with CDR decoded and encoded by @foxglove/rosmsg2-serialization from the schemas the bridge
// advertises (what the Foxglove app does). Writes what it observed as JSON to argv[3]; the
// C++ test that started it checks the values against what it published on DDS.
// Usage: node foxglove_client.mjs ws[s]://127.0.0.1:PORT RESULT.json MAX_MESSAGE_BYTES
// (for wss://, NODE_EXTRA_CA_CERTS names the certificate the client trusts)
import fs from "node:fs";
import WebSocket from "ws";
import wsProtocol from "@foxglove/ws-protocol";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

const { FoxgloveClient } = wsProtocol;
const [url, resultPath, maxBytesText] = process.argv.slice(2);
const maxMessageBytes = Number(maxBytesText);
const result = { statuses: [], failures: [] };

function deadline(ms, what) {
  return new Promise((_, reject) => setTimeout(() => reject(new Error(`timeout: ${what}`)), ms));
}
function waitFor(predicate, ms, what) {
  return Promise.race([
    new Promise((resolve) => {
      const tick = () => (predicate() ? resolve() : setTimeout(tick, 20));
      tick();
    }),
    deadline(ms, what),
  ]);
}
const definitions = (schema) => parse(schema, { ros2: true });

async function main() {
  const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  const client = new FoxgloveClient({ ws });
  let channels = [];
  let services = [];
  const messages = new Map(); // subscription id -> decoded messages
  const readers = new Map(); // subscription id -> MessageReader
  const responses = [];
  client.on("serverInfo", (info) => (result.serverInfo = info));
  client.on("advertise", (c) => (channels = channels.concat(c)));
  client.on("advertiseServices", (s) => (services = services.concat(s)));
  client.on("status", (s) => result.statuses.push(s));
  client.on("serviceCallFailure", (f) => result.failures.push(f));
  client.on("serviceCallResponse", (r) => responses.push(r));
  client.on("message", ({ subscriptionId, data }) => {
    const reader = readers.get(subscriptionId);
    if (!reader) return;
    const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
    if (!messages.has(subscriptionId)) messages.set(subscriptionId, []);
    messages.get(subscriptionId).push({ header: Array.from(bytes.slice(0, 4)), msg: reader.readMessage(bytes) });
  });

  await waitFor(() => result.serverInfo && channels.length > 0 && services.length > 0, 10000, "advertisements");
  result.protocol = ws.protocol;
  result.channels = channels.map(({ id, topic, encoding, schemaName, schemaEncoding }) => ({
    id, topic, encoding, schemaName, schemaEncoding,
  }));
  result.services = services.map(({ id, name, type }) => ({ id, name, type }));
  // Every advertised schema must parse as the Foxglove app parses it, or it cannot show the topic.
  result.unparsableSchemas = [];
  for (const c of channels) {
    try { new MessageReader(definitions(c.schema)); } catch (e) { result.unparsableSchemas.push(`${c.topic}: ${e.message}`); }
  }
  for (const s of services) {
    for (const part of ["request", "response"]) {
      try { new MessageReader(definitions(s[part].schema)); } catch (e) { result.unparsableSchemas.push(`${s.name} ${part}: ${e.message}`); }
    }
  }
  const channel = (topic) => channels.find((c) => c.topic === topic);
  const subscribe = (topic) => {
    const c = channel(topic);
    const id = client.subscribe(c.id);
    readers.set(id, new MessageReader(definitions(c.schema)));
    return id;
  };

  // 1. Subscribe /odom and decode the CDR Odometry.
  const odomSub = subscribe("/odom");
  await waitFor(() => messages.get(odomSub)?.length > 0, 15000, "an /odom message");
  const odom = messages.get(odomSub)[0];
  result.odom = {
    encapsulation: odom.header,
    frame_id: odom.msg.header.frame_id,
    child_frame_id: odom.msg.child_frame_id,
    x: odom.msg.pose.pose.position.x,
    y: odom.msg.pose.pose.position.y,
    qz: odom.msg.pose.pose.orientation.z,
    qw: odom.msg.pose.pose.orientation.w,
    vx: odom.msg.twist.twist.linear.x,
  };

  // 2. Publish a mission through clientPublish, encoded from the advertised schemas.
  const echoSub = subscribe("/waypoint_speeds"); // the bridge relays what it published, latched
  const poseArrayWriter = new MessageWriter(definitions(channel("/waypoints").schema));
  const speedsWriter = new MessageWriter(definitions(channel("/waypoint_speeds").schema));
  const waypointsChannel = client.advertise({ topic: "/waypoints", encoding: "cdr", schemaName: "geometry_msgs/msg/PoseArray" });
  const speedsChannel = client.advertise({ topic: "/waypoint_speeds", encoding: "cdr", schemaName: "std_msgs/msg/Float32MultiArray" });
  const pose = (x, y) => ({ position: { x, y, z: 0 }, orientation: { x: 0, y: 0, z: 0, w: 1 } });
  client.sendMessage(waypointsChannel, poseArrayWriter.writeMessage({
    header: { stamp: { sec: 0, nanosec: 0 }, frame_id: "odom" },
    poses: [pose(1.5, 0.0), pose(3.0, 0.5), pose(4.5, -0.5)],
  }));
  client.sendMessage(speedsChannel, speedsWriter.writeMessage({
    layout: { dim: [], data_offset: 0 },
    data: new Float32Array([0.5, 0.0, 0.25]),
  }));
  await waitFor(() => messages.get(echoSub)?.length > 0, 10000, "the /waypoint_speeds echo");
  result.speedsEcho = Array.from(messages.get(echoSub)[0].msg.data);

  // 2b. A second client subscribing to the latched topic while the first still holds it gets
  // the last sample at once (the bridge's reader exists already, so DDS would not resend it).
  const second = new FoxgloveClient({ ws: new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]) });
  let secondChannels = [];
  const secondData = [];
  second.on("advertise", (c) => (secondChannels = secondChannels.concat(c)));
  await waitFor(() => secondChannels.length > 0, 10000, "the second client's advertisements");
  const speedsChannelInfo = secondChannels.find((c) => c.topic === "/waypoint_speeds");
  const secondSub = second.subscribe(speedsChannelInfo.id);
  second.on("message", ({ subscriptionId, data }) => {
    if (subscriptionId !== secondSub) return;
    const reader = new MessageReader(definitions(speedsChannelInfo.schema));
    secondData.push(Array.from(reader.readMessage(new Uint8Array(data.buffer, data.byteOffset, data.byteLength)).data));
  });
  await waitFor(() => secondData.length > 0, 10000, "the latched sample on the second client");
  result.secondClientSpeeds = secondData[0];
  second.close();

  // 3. Call /track_controller/start (std_srvs/Trigger) and decode the CDR response.
  const start = services.find((s) => s.name === "/track_controller/start");
  const responseReader = new MessageReader(definitions(start.response?.schema ?? start.responseSchema));
  client.sendServiceCallRequest({ serviceId: start.id, callId: 41, encoding: "cdr", data: new Uint8Array([0, 1, 0, 0, 0]) });
  await waitFor(() => responses.length > 0 || result.failures.length > 0, 10000, "the start reply");
  if (responses.length > 0) {
    const r = responses[0];
    result.startReply = {
      callId: r.callId, serviceId: r.serviceId, encoding: r.encoding,
      ...responseReader.readMessage(new Uint8Array(r.data.buffer, r.data.byteOffset, r.data.byteLength)),
    };
  }

  // 3b. A service without a server fails with the reason instead of hanging.
  const stop = services.find((s) => s.name === "/track_controller/stop");
  client.sendServiceCallRequest({ serviceId: stop.id, callId: 42, encoding: "cdr", data: new Uint8Array([0, 1, 0, 0, 0]) });
  await waitFor(() => result.failures.some((f) => f.callId === 42), 10000, "the stop failure");
  result.stopFailure = result.failures.find((f) => f.callId === 42);

  // 4. Bad input on the same connection: each must get an error status, none may close it.
  const before = result.statuses.length;
  ws.send("{this is not json");
  ws.send(JSON.stringify({ op: "frobnicate" }));
  ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id: 900, channelId: 9999 }] }));
  ws.send(JSON.stringify({ op: "unsubscribe", subscriptionIds: ["x"] }));
  ws.send(Buffer.from([0x09, 1, 2, 3]));
  ws.send(Buffer.from([0x01, 77, 0, 0, 0, 0, 1, 0, 0]));
  ws.send(Buffer.from([0x02, 1, 0]));
  ws.send("x".repeat(maxMessageBytes + 1));
  client.sendMessage(waypointsChannel, new Uint8Array([0, 1, 0, 0, 1, 2])); // not a PoseArray
  await waitFor(() => result.statuses.length >= before + 9, 10000, "nine error statuses");
  result.badInputStatuses = result.statuses.slice(before).map((s) => ({ level: s.level, message: s.message }));

  // 5. Still served: a fresh subscription on the same connection delivers again.
  client.unsubscribe(odomSub);
  const again = subscribe("/odom");
  await waitFor(() => messages.get(again)?.length > 0, 10000, "/odom after the bad input");
  result.servedAfterBadInput = true;

  // 6. A frame above the hard limit closes only that connection (1009), not the bridge.
  const big = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  await new Promise((resolve, reject) => { big.on("open", resolve); big.on("error", reject); });
  const closed = new Promise((resolve) => big.on("close", (code) => resolve(code)));
  big.send(Buffer.alloc(2 * maxMessageBytes + 100, 1));
  result.hardLimitCloseCode = await Promise.race([closed, deadline(10000, "the close of an oversized frame")]);

  // 7. A client offering no Foxglove subprotocol is refused at the handshake.
  const plain = new WebSocket(url, ["something.else"]);
  result.plainClient = await new Promise((resolve) => {
    plain.on("open", () => resolve("opened"));
    plain.on("unexpected-response", (_, res) => resolve(`http ${res.statusCode}`));
    plain.on("error", (e) => resolve(`error ${e.message}`));
  });
  // 8. The newer subprotocol name is accepted too.
  const sdk = new WebSocket(url, ["foxglove.sdk.v1"]);
  result.sdkServerInfo = await Promise.race([
    new Promise((resolve) => sdk.on("message", (data) => resolve(JSON.parse(data.toString()).op))),
    deadline(10000, "serverInfo on foxglove.sdk.v1"),
  ]);
  result.sdkProtocol = sdk.protocol;
  sdk.close();

  // 9. The mission page over HTTP (HTTPS for wss://) on the same port; nothing outside the web
  // root. The pages need the token too (the bridge may run with one): as a Bearer header.
  const wsUrl = new URL(url);
  const http = `${wsUrl.protocol === "wss:" ? "https" : "http"}://${wsUrl.host}`;
  result.pageOrigin = http;
  const token = wsUrl.searchParams.get("token");
  const headers = token ? { Authorization: `Bearer ${token}` } : {};
  const fetch = (u) => globalThis.fetch(u, { headers });
  const index = await fetch(`${http}/`);
  result.httpIndex = { status: index.status, type: index.headers.get("content-type"), hasTitle: (await index.text()).includes("orchard_nav mission") };
  result.httpMissing = (await fetch(`${http}/no_such_file.js`)).status;
  result.httpTraversal = (await fetch(`${http}/%2e%2e/%2e%2e/etc/passwd`)).status;
  client.close();
}

main()
  .then(() => {
    fs.writeFileSync(resultPath, JSON.stringify(result, null, 1));
    process.exit(0);
  })
  .catch((e) => {
    result.error = String(e?.stack ?? e);
    fs.writeFileSync(resultPath, JSON.stringify(result, null, 1));
    console.error(result.error);
    process.exit(1);
  });
