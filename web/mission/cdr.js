// Classic CDR (XCDR1) as ROS 2 puts it on the wire: a 4-byte encapsulation header (00 01 00 00
// for little endian), then the body, each primitive aligned to its size counted from the
// start of the body. Only the message types the mission page uses are decoded and encoded,
// field by field in .msg order.

export class CdrReader {
  constructor(bytes) {
    if (bytes.byteLength < 4) throw new Error("CDR: shorter than its encapsulation header");
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.little = this.view.getUint8(1) === 1;
    this.offset = 4;
  }
  align(n) {
    const body = this.offset - 4;
    this.offset += (n - (body % n)) % n;
  }
  need(n) {
    if (this.offset + n > this.view.byteLength) throw new Error("CDR: message ends early");
  }
  u8() { this.need(1); return this.view.getUint8(this.offset++); }
  bool() { return this.u8() !== 0; }
  u32() { this.align(4); this.need(4); const v = this.view.getUint32(this.offset, this.little); this.offset += 4; return v; }
  i32() { this.align(4); this.need(4); const v = this.view.getInt32(this.offset, this.little); this.offset += 4; return v; }
  f32() { this.align(4); this.need(4); const v = this.view.getFloat32(this.offset, this.little); this.offset += 4; return v; }
  f64() { this.align(8); this.need(8); const v = this.view.getFloat64(this.offset, this.little); this.offset += 8; return v; }
  string() {
    const n = this.u32(); // bytes including the terminating NUL
    this.need(n);
    const bytes = new Uint8Array(this.view.buffer, this.view.byteOffset + this.offset, Math.max(n - 1, 0));
    this.offset += n;
    return new TextDecoder().decode(bytes);
  }
  bytes() {
    const n = this.u32();
    this.need(n);
    const out = new Uint8Array(this.view.buffer, this.view.byteOffset + this.offset, n);
    this.offset += n;
    return out;
  }
  sequence(readOne) {
    const n = this.u32();
    if (n > this.view.byteLength) throw new Error("CDR: sequence longer than the message");
    const out = [];
    for (let i = 0; i < n; ++i) out.push(readOne(this));
    return out;
  }
}

export class CdrWriter {
  constructor() {
    this.buffer = new ArrayBuffer(256);
    this.view = new DataView(this.buffer);
    this.offset = 0;
    this.raw([0x00, 0x01, 0x00, 0x00]); // XCDR1, little endian
  }
  reserve(n) {
    if (this.offset + n <= this.buffer.byteLength) return;
    const bigger = new ArrayBuffer(Math.max(this.buffer.byteLength * 2, this.offset + n));
    new Uint8Array(bigger).set(new Uint8Array(this.buffer, 0, this.offset));
    this.buffer = bigger;
    this.view = new DataView(bigger);
  }
  align(n) {
    const pad = (n - ((this.offset - 4) % n)) % n;
    this.reserve(pad);
    for (let i = 0; i < pad; ++i) this.view.setUint8(this.offset++, 0);
  }
  raw(bytes) { this.reserve(bytes.length); new Uint8Array(this.buffer).set(bytes, this.offset); this.offset += bytes.length; }
  u8(v) { this.reserve(1); this.view.setUint8(this.offset++, v); }
  u32(v) { this.align(4); this.reserve(4); this.view.setUint32(this.offset, v, true); this.offset += 4; }
  i32(v) { this.align(4); this.reserve(4); this.view.setInt32(this.offset, v, true); this.offset += 4; }
  f32(v) { this.align(4); this.reserve(4); this.view.setFloat32(this.offset, v, true); this.offset += 4; }
  f64(v) { this.align(8); this.reserve(8); this.view.setFloat64(this.offset, v, true); this.offset += 8; }
  string(s) {
    const bytes = new TextEncoder().encode(s);
    this.u32(bytes.length + 1);
    this.raw(bytes);
    this.u8(0);
  }
  data() { return new Uint8Array(this.buffer, 0, this.offset); }
}

// ---- std_msgs, geometry_msgs ----

const readTime = (r) => ({ sec: r.i32(), nanosec: r.u32() });
const readHeader = (r) => ({ stamp: readTime(r), frame_id: r.string() });
const readPoint = (r) => ({ x: r.f64(), y: r.f64(), z: r.f64() });
const readQuaternion = (r) => ({ x: r.f64(), y: r.f64(), z: r.f64(), w: r.f64() });
const readPose = (r) => ({ position: readPoint(r), orientation: readQuaternion(r) });
const skipCovariance = (r) => { for (let i = 0; i < 36; ++i) r.f64(); };

/// Yaw [rad] of a quaternion (rotation about z, as for a planar robot).
export function yawOf(q) {
  return Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

/// nav_msgs/msg/Odometry → {header, child_frame_id, pose, twist: {linear, angular}}.
export function decodeOdometry(bytes) {
  const r = new CdrReader(bytes);
  const header = readHeader(r);
  const child_frame_id = r.string();
  const pose = readPose(r);
  skipCovariance(r);
  const linear = readPoint(r);
  const angular = readPoint(r);
  return { header, child_frame_id, pose, twist: { linear, angular } };
}

/// nav_msgs/msg/Path → {header, poses: [Pose]}.
export function decodePath(bytes) {
  const r = new CdrReader(bytes);
  const header = readHeader(r);
  const poses = r.sequence((s) => { readHeader(s); return readPose(s); });
  return { header, poses };
}

/// geometry_msgs/msg/PoseArray → {header, poses: [Pose]}.
export function decodePoseArray(bytes) {
  const r = new CdrReader(bytes);
  return { header: readHeader(r), poses: r.sequence(readPose) };
}

/// std_msgs/msg/Float32MultiArray → {data: [number]} (the layout is read and dropped).
export function decodeFloat32MultiArray(bytes) {
  const r = new CdrReader(bytes);
  r.sequence((s) => ({ label: s.string(), size: s.u32(), stride: s.u32() }));
  r.u32();
  return { data: r.sequence((s) => s.f32()) };
}

/// std_srvs/srv/Trigger_Response → {success, message}.
export function decodeTriggerResponse(bytes) {
  const r = new CdrReader(bytes);
  return { success: r.bool(), message: r.string() };
}

/// std_msgs/msg/String → {data}.
export function decodeString(bytes) {
  return { data: new CdrReader(bytes).string() };
}

/// sensor_msgs/msg/PointCloud2 → {header, points: Float32Array [x0, y0, x1, y1, …]}: the x and
/// y fields (FLOAT32) of every point, at most `maxPoints` of them (evenly thinned).
export function decodeCloudXY(bytes, maxPoints = 20000) {
  const r = new CdrReader(bytes);
  const header = readHeader(r);
  const height = r.u32();
  const width = r.u32();
  const fields = r.sequence((s) => ({ name: s.string(), offset: s.u32(), datatype: s.u8(), count: s.u32() }));
  const bigEndian = r.bool();
  const pointStep = r.u32();
  r.u32(); // row_step
  const data = r.bytes();
  const fx = fields.find((f) => f.name === "x" && f.datatype === 7);
  const fy = fields.find((f) => f.name === "y" && f.datatype === 7);
  const n = height * width;
  if (!fx || !fy || pointStep === 0 || n * pointStep > data.byteLength) return { header, points: new Float32Array(0) };
  const stride = Math.max(1, Math.ceil(n / maxPoints));
  const view = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const out = new Float32Array(2 * Math.ceil(n / stride));
  let k = 0;
  for (let i = 0; i < n; i += stride) {
    const x = view.getFloat32(i * pointStep + fx.offset, !bigEndian);
    const y = view.getFloat32(i * pointStep + fy.offset, !bigEndian);
    if (Number.isFinite(x) && Number.isFinite(y)) { out[k++] = x; out[k++] = y; }
  }
  return { header, points: out.subarray(0, k) };
}

// ---- encoders ----

function writeHeader(w, frameId, stampNs) {
  w.i32(Math.floor(stampNs / 1e9));
  w.u32(Math.round(stampNs % 1e9));
  w.string(frameId);
}

/// geometry_msgs/msg/PoseArray from planar poses [{x, y, yaw}].
export function encodePoseArray(frameId, poses, stampNs = Date.now() * 1e6) {
  const w = new CdrWriter();
  writeHeader(w, frameId, stampNs);
  w.u32(poses.length);
  for (const p of poses) {
    w.f64(p.x); w.f64(p.y); w.f64(0);
    w.f64(0); w.f64(0); w.f64(Math.sin(p.yaw / 2)); w.f64(Math.cos(p.yaw / 2));
  }
  return w.data();
}

/// std_msgs/msg/Float32MultiArray with one dimension labelled `label`.
export function encodeFloat32MultiArray(values, label = "waypoints") {
  const w = new CdrWriter();
  w.u32(1); // layout.dim
  w.string(label);
  w.u32(values.length);
  w.u32(values.length);
  w.u32(0); // layout.data_offset
  w.u32(values.length);
  for (const v of values) w.f32(v);
  return w.data();
}

/// std_srvs/srv/Trigger_Request: empty, so rosidl's one placeholder byte.
export function encodeTriggerRequest() {
  const w = new CdrWriter();
  w.u8(0);
  return w.data();
}
