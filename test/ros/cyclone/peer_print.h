/* Lines the Cyclone DDS peer prints on stdout: the key fields of every received sample, as
 * Cyclone's own generated C types decode them, and the remote endpoints and participants that
 * Cyclone's built-in discovery topics report. Every line is flushed at once, so a test reading
 * the file while the peer runs sees complete lines. */
#ifndef ORCHARD_NAV_TEST_CYCLONE_PEER_PRINT_H
#define ORCHARD_NAV_TEST_CYCLONE_PEER_PRINT_H

#include "dds/dds.h"
#include "geometry_msgs/msg/Twist.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "sensor_msgs/msg/PointCloud2.h"

/* `RECV twist linear.x=… …`: every double as %.17g, which round-trips exactly. */
void print_twist(const geometry_msgs_msg_dds__Twist_* m);
void print_odometry(const nav_msgs_msg_dds__Odometry_* m);
/* Includes `data_fnv=`, the 32-bit FNV-1a hash of the data bytes, so the whole payload is
 * checked without printing it. */
void print_point_cloud2(const sensor_msgs_msg_dds__PointCloud2_* m);
void print_path(const nav_msgs_msg_dds__Path_* m);

/* `ENDPOINT pub|sub <topic> <type> <user_data>`; USER_DATA bytes outside printable ASCII as
 * \xNN, an absent USER_DATA as `-`. */
void print_endpoint(const char* kind, const dds_builtintopic_endpoint_t* e);
/* `PARTICIPANT <user_data>`. */
void print_participant(const dds_builtintopic_participant_t* p);

#endif
