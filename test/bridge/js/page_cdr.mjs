// The mission page's hand-written CDR codec (web/mission/cdr.js) against the independent one the
// Foxglove app uses (@foxglove/rosmsg2-serialization), with the schemas the bridge advertises.
// Usage: node page_cdr.mjs SCHEMAS.json PATH/TO/cdr.js — prints one line per check, exits 1 on a
// failure.
import assert from "node:assert/strict";
import fs from "node:fs";
import { pathToFileURL } from "node:url";
import { parse } from "@foxglove/rosmsg";
import { MessageReader, MessageWriter } from "@foxglove/rosmsg2-serialization";

const [schemasPath, cdrPath] = process.argv.slice(2);
const schemas = JSON.parse(fs.readFileSync(schemasPath, "utf8"));
const cdr = await import(pathToFileURL(cdrPath).href);
const definitions = (type) => parse(schemas[type], { ros2: true });
const write = (type, msg) => new MessageWriter(definitions(type)).writeMessage(msg);
const read = (type, bytes) => new MessageReader(definitions(type)).readMessage(bytes);

let failures = 0;
function check(name, f) {
  try { f(); console.log(`ok   ${name}`); } catch (e) { ++failures; console.log(`FAIL ${name}: ${e.message}`); }
}

const stamp = { sec: 1700000000, nanosec: 123456789 };
const covariance = Array.from({ length: 36 }, (_, i) => i * 0.5);
const pose = (x, y, z, qz, qw) => ({ position: { x, y, z }, orientation: { x: 0, y: 0, z: qz, w: qw } });

check("Odometry decodes field by field (odd-length frame ids shift the alignment)", () => {
  const bytes = write("nav_msgs/msg/Odometry", {
    header: { stamp, frame_id: "odo" },
    child_frame_id: "base_link_x",
    pose: { pose: pose(1.25, -2.5, 0.125, Math.sqrt(0.5), Math.sqrt(0.5)), covariance },
    twist: { twist: { linear: { x: 0.375, y: 0, z: 0 }, angular: { x: 0, y: 0, z: -0.75 } }, covariance },
  });
  const m = cdr.decodeOdometry(bytes);
  assert.deepEqual(m.header, { stamp, frame_id: "odo" });
  assert.equal(m.child_frame_id, "base_link_x");
  assert.deepEqual(m.pose.position, { x: 1.25, y: -2.5, z: 0.125 });
  assert.equal(m.twist.linear.x, 0.375);
  assert.equal(m.twist.angular.z, -0.75);
  // yaw of (0, 0, sin 45°, cos 45°) is 90°
  assert.ok(Math.abs(cdr.yawOf(m.pose.orientation) - Math.PI / 2) < 1e-12);
});

check("Path decodes every pose", () => {
  const bytes = write("nav_msgs/msg/Path", {
    header: { stamp, frame_id: "odom" },
    poses: [
      { header: { stamp, frame_id: "a" }, pose: pose(1, 2, 0, 0, 1) },
      { header: { stamp, frame_id: "bcde" }, pose: pose(-3, 4.5, 0, 0, 1) },
    ],
  });
  const m = cdr.decodePath(bytes);
  assert.equal(m.poses.length, 2);
  assert.deepEqual(m.poses[1].position, { x: -3, y: 4.5, z: 0 });
});

check("PoseArray and Float32MultiArray decode", () => {
  const poses = cdr.decodePoseArray(write("geometry_msgs/msg/PoseArray", {
    header: { stamp, frame_id: "odom" }, poses: [pose(1.5, 0, 0, 0, 1), pose(3, 0.5, 0, 0, 1)],
  }));
  assert.equal(poses.header.frame_id, "odom");
  assert.deepEqual(poses.poses.map((p) => [p.position.x, p.position.y]), [[1.5, 0], [3, 0.5]]);
  const speeds = cdr.decodeFloat32MultiArray(write("std_msgs/msg/Float32MultiArray", {
    layout: { dim: [{ label: "wp", size: 3, stride: 3 }], data_offset: 0 }, data: new Float32Array([0.5, 0, 0.25]),
  }));
  assert.deepEqual(Array.from(speeds.data), [0.5, 0, 0.25]);
});

check("Trigger response decodes", () => {
  const r = cdr.decodeTriggerResponse(write("std_srvs/srv/Trigger_Response", { success: true, message: "started" }));
  assert.deepEqual(r, { success: true, message: "started" });
});

check("PointCloud2 x/y of FLOAT32 fields at their offsets, non-finite points dropped", () => {
  // x y z intensity as float32 at offsets 0 4 8 12, point_step 16; the second point is NaN.
  const points = [[1, 2, 0.5, 7], [NaN, 0, 0, 0], [-3.5, 4.25, 1, 9]];
  const data = new Uint8Array(16 * points.length);
  const view = new DataView(data.buffer);
  points.forEach((p, i) => p.forEach((v, j) => view.setFloat32(16 * i + 4 * j, v, true)));
  const field = (name, offset) => ({ name, offset, datatype: 7, count: 1 });
  const bytes = write("sensor_msgs/msg/PointCloud2", {
    header: { stamp, frame_id: "odom" }, height: 1, width: 3,
    fields: [field("x", 0), field("y", 4), field("z", 8), field("intensity", 12)],
    is_bigendian: false, point_step: 16, row_step: 48, data, is_dense: false,
  });
  assert.deepEqual(Array.from(cdr.decodeCloudXY(bytes).points), [1, 2, -3.5, 4.25]);
});

check("encodePoseArray reads back with the Foxglove reader", () => {
  const m = read("geometry_msgs/msg/PoseArray", cdr.encodePoseArray("odom", [{ x: 1.5, y: -0.5, yaw: Math.PI / 2 }, { x: 3, y: 0, yaw: 0 }], 2.5e9));
  assert.equal(m.header.frame_id, "odom");
  assert.equal(m.header.stamp.sec, 2);
  assert.equal(m.header.stamp.nsec ?? m.header.stamp.nanosec, 500000000); // the reader says nsec
  assert.equal(m.poses.length, 2);
  assert.deepEqual(m.poses[0].position, { x: 1.5, y: -0.5, z: 0 });
  assert.ok(Math.abs(m.poses[0].orientation.z - Math.sqrt(0.5)) < 1e-12);
  assert.ok(Math.abs(m.poses[0].orientation.w - Math.sqrt(0.5)) < 1e-12);
  assert.equal(m.poses[1].orientation.w, 1);
});

check("encodeFloat32MultiArray reads back with the Foxglove reader", () => {
  const m = read("std_msgs/msg/Float32MultiArray", cdr.encodeFloat32MultiArray([0.5, 0, 0.25]));
  assert.deepEqual(Array.from(m.data), [0.5, 0, 0.25]);
  assert.deepEqual(m.layout.dim, [{ label: "waypoints", size: 3, stride: 3 }]);
  assert.equal(m.layout.data_offset, 0);
});

check("encodeTriggerRequest is the header and rosidl's placeholder byte", () => {
  assert.deepEqual(Array.from(cdr.encodeTriggerRequest()), [0, 1, 0, 0, 0]);
});

check("truncated or lying messages throw instead of reading past the end", () => {
  const bytes = write("nav_msgs/msg/Odometry", {
    header: { stamp, frame_id: "odom" }, child_frame_id: "base_link",
    pose: { pose: pose(0, 0, 0, 0, 1), covariance }, twist: { twist: { linear: { x: 0, y: 0, z: 0 }, angular: { x: 0, y: 0, z: 0 } }, covariance },
  });
  // Cut inside the pose covariance (the twist is read after it).
  assert.throws(() => cdr.decodeOdometry(bytes.subarray(0, bytes.length / 2)), /ends early/);
  assert.throws(() => cdr.decodeOdometry(new Uint8Array([0, 1])), /header/);
  const huge = new Uint8Array([0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0xff, 0xff, 0xff, 0x7f]);
  assert.throws(() => cdr.decodePoseArray(huge), /sequence|ends early/);
});

process.exit(failures === 0 ? 0 : 1);
