// A small Foxglove WebSocket protocol (v1) client for the browser: subscribe by topic name,
// publish on client channels, call services. Binary integers are little endian.

const SUBPROTOCOL = "foxglove.websocket.v1";

export class FoxgloveConnection extends EventTarget {
  constructor(url) {
    super();
    this.url = url;
    this.channels = new Map(); // topic -> advertised channel
    this.services = new Map(); // name -> advertised service
    this.handlers = new Map(); // subscription id -> (bytes, timestamp) => void
    this.clientChannels = new Map(); // topic -> client channel id
    this.pendingCalls = new Map(); // call id -> {resolve, reject}
    this.nextSubscriptionId = 1;
    this.nextClientChannelId = 1;
    this.nextCallId = 1;
    this.wanted = new Map(); // topic -> handler, (re)subscribed whenever the topic is advertised
    this.connect();
  }

  emit(type, detail) { this.dispatchEvent(new CustomEvent(type, { detail })); }

  connect() {
    const ws = new WebSocket(this.url, [SUBPROTOCOL]);
    ws.binaryType = "arraybuffer";
    this.ws = ws;
    ws.onopen = () => this.emit("open", {});
    ws.onclose = (e) => {
      this.channels.clear();
      this.services.clear();
      this.handlers.clear();
      this.clientChannels.clear();
      for (const { reject } of this.pendingCalls.values()) reject(new Error("connection closed"));
      this.pendingCalls.clear();
      this.emit("close", { code: e.code, reason: e.reason });
      setTimeout(() => this.connect(), 2000); // the bridge may restart
    };
    ws.onmessage = (e) => (typeof e.data === "string" ? this.onText(e.data) : this.onBinary(e.data));
  }

  get connected() { return this.ws.readyState === WebSocket.OPEN; }

  onText(text) {
    const m = JSON.parse(text);
    switch (m.op) {
      case "serverInfo":
        this.emit("serverInfo", m);
        break;
      case "advertise":
        for (const c of m.channels) {
          this.channels.set(c.topic, c);
          const handler = this.wanted.get(c.topic);
          if (handler) this.subscribeChannel(c, handler);
        }
        this.emit("advertise", m.channels);
        break;
      case "unadvertise":
        for (const [topic, c] of this.channels) if (m.channelIds.includes(c.id)) this.channels.delete(topic);
        break;
      case "advertiseServices":
        for (const s of m.services) this.services.set(s.name, s);
        this.emit("services", m.services);
        break;
      case "status":
        this.emit("status", m);
        break;
      case "serviceCallFailure": {
        const call = this.pendingCalls.get(m.callId);
        if (call) { this.pendingCalls.delete(m.callId); call.reject(new Error(m.message)); }
        break;
      }
      default:
        break;
    }
  }

  onBinary(buffer) {
    const view = new DataView(buffer);
    const op = view.getUint8(0);
    if (op === 0x01) {
      const handler = this.handlers.get(view.getUint32(1, true));
      if (handler) handler(new Uint8Array(buffer, 13), view.getBigUint64(5, true));
    } else if (op === 0x03) {
      const callId = view.getUint32(5, true);
      const encodingLength = view.getUint32(9, true);
      const call = this.pendingCalls.get(callId);
      if (call) { this.pendingCalls.delete(callId); call.resolve(new Uint8Array(buffer, 13 + encodingLength)); }
    }
  }

  /// Calls `handler(bytes, timestampNs)` for every message on `topic`, now or once advertised.
  subscribe(topic, handler) {
    this.wanted.set(topic, handler);
    const c = this.channels.get(topic);
    if (c && this.connected) this.subscribeChannel(c, handler);
  }

  subscribeChannel(channel, handler) {
    const id = this.nextSubscriptionId++;
    this.handlers.set(id, handler);
    this.ws.send(JSON.stringify({ op: "subscribe", subscriptions: [{ id, channelId: channel.id }] }));
  }

  /// Sends CDR bytes on `topic` (advertised as a client channel of `schemaName` on first use).
  publish(topic, schemaName, bytes) {
    if (!this.connected) throw new Error("not connected to the bridge");
    let id = this.clientChannels.get(topic);
    if (id === undefined) {
      id = this.nextClientChannelId++;
      this.clientChannels.set(topic, id);
      this.ws.send(JSON.stringify({ op: "advertise", channels: [{ id, topic, encoding: "cdr", schemaName }] }));
    }
    const frame = new Uint8Array(5 + bytes.byteLength);
    const view = new DataView(frame.buffer);
    view.setUint8(0, 0x01);
    view.setUint32(1, id, true);
    frame.set(bytes, 5);
    this.ws.send(frame);
  }

  /// Calls a service with CDR request bytes; resolves to the CDR response bytes.
  call(name, requestBytes) {
    const service = this.services.get(name);
    if (!service || !this.connected) return Promise.reject(new Error(`${name} is not offered by the bridge`));
    const callId = this.nextCallId++;
    const encoding = new TextEncoder().encode("cdr");
    const frame = new Uint8Array(13 + encoding.length + requestBytes.byteLength);
    const view = new DataView(frame.buffer);
    view.setUint8(0, 0x02);
    view.setUint32(1, service.id, true);
    view.setUint32(5, callId, true);
    view.setUint32(9, encoding.length, true);
    frame.set(encoding, 13);
    frame.set(requestBytes, 13 + encoding.length);
    return new Promise((resolve, reject) => {
      this.pendingCalls.set(callId, { resolve, reject });
      this.ws.send(frame);
    });
  }
}
