// The point type every perception stage exchanges: three floats, no padding, no PCL.
#pragma once

namespace orchard_nav::perception {

/// A 3D point in metres. The frame is stated by whoever holds it (sensor, base_link or odom).
struct Point3f {
  float x = 0.0F;
  float y = 0.0F;
  float z = 0.0F;
};

}  // namespace orchard_nav::perception
