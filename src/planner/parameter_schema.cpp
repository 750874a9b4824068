// The planner's parameter table. To add a parameter: a member with its default and doc comment
// in planner/parameters.hpp, one row here; the node declares it, describe_parameters serves it,
// and docs/parameters.md gets its row from `orchard_nav_parameter_tables --update`.
// Cross-field rules (nominal_speed <= max_speed, ...) are in Parameters::validate().
#include "orchard_nav/planner/parameter_schema.hpp"

namespace orchard_nav::planner {

const parameters::Schema<Parameters>& parameterSchema() {
  using namespace orchard_nav::parameters;
  using P = Parameters;
  constexpr auto kRo = Mutability::kReadOnly;
  constexpr auto kDyn = Mutability::kDynamic;
  static const Schema<P> kSchema{
      "planner",
      {
          field<&P::robot_length>("robot_length", "m", openClosed(0, 100), kRo, "L, robot length"),
          field<&P::robot_width>("robot_width", "m", openClosed(0, 100), kRo, "W, robot width"),
          field<&P::safety_buffer>("safety_buffer", "m", closed(0, 100), kRo,
                                   "delta, added to the circumscribed radius: d_safe"),
          field<&P::spline_degree>("spline_degree", "", closed(2, 5), kRo,
                                   "P_b, degree of the uniform B-spline"),
          field<&P::knot_interval>("knot_interval", "s", openClosed(0, 5), kRo,
                                   "Delta t, uniform knot interval"),
          field<&P::horizon>("horizon", "m", openClosed(0, 100), kDyn,
                             "length of task path planned over"),
          field<&P::nominal_speed>("nominal_speed", "m/s", openClosed(0, 100), kDyn,
                                   "speed where the task path gives none, <= max_speed"),
          field<&P::lambda_smoothness>("lambda_smoothness", "", openClosed(0, 1e9), kDyn,
                                       "lambda_s, weight of J_s = sum ||A_i||^2"),
          field<&P::lambda_collision>("lambda_collision", "", openClosed(0, 1e9), kDyn,
                                      "lambda_c, weight of J_c = sum d_i^3"),
          field<&P::lambda_feasibility>("lambda_feasibility", "", closed(0, 1e9), kDyn,
                                        "lambda_k, weight of the feasibility term J_k"),
          field<&P::lambda_velocity>("lambda_velocity", "", closed(0, 1e9), kDyn,
                                     "lambda_v, weight of the velocity penalties in J_k"),
          field<&P::lambda_acceleration>("lambda_acceleration", "", closed(0, 1e9), kDyn,
                                         "lambda_a, weight of the acceleration penalties in J_k"),
          field<&P::lambda_curvature>(
              "lambda_curvature", "", closed(0, 1e9), kDyn,
              "extension: weight of the control-polygon curvature penalty, 0 = off"),
          field<&P::lambda_path>(
              "lambda_path", "", closed(0, 1e9), kDyn,
              "extension: pull of free control points to the task path, 0 = paper"),
          field<&P::lambda_clearance>(
              "lambda_clearance", "", closed(0, 1e9), kDyn,
              "extension: penalty on the curve within d_safe + clearance_margin, 0 = paper"),
          field<&P::curvature_max>("curvature_max", "1/m", openClosed(0, 1e6), kDyn,
                                   "kappa_max of the curvature extension"),
          field<&P::max_speed>("max_speed", "m/s", openClosed(0, 100), kDyn,
                               "v_max, soft speed limit"),
          field<&P::max_acceleration>("max_acceleration", "m/s^2", openClosed(0, 100), kDyn,
                                      "a_max, soft acceleration limit and braking of stops"),
          field<&P::astar_resolution>("astar_resolution", "m", closed(0.02, 1), kRo,
                                      "cell size of the OctoMap occupancy and the A* grid"),
          field<&P::clearance_margin>(
              "clearance_margin", "m", closed(0, 1), kDyn,
              "optimiser's clearance buffer over d_safe for the collision set and A*"),
          field<&P::window_margin>("window_margin", "m", closed(0.5, 50), kRo,
                                   "margin around the initial trajectory for obstacles and A*"),
          field<&P::max_iterations>("max_iterations", "", closed(1, 100000), kRo,
                                    "iteration cap per L-BFGS solve"),
          field<&P::max_solve_time>("max_solve_time", "s", openClosed(0, 10), kDyn,
                                    "wall-time cap of one cycle's optimisation, retries included"),
          field<&P::gradient_tolerance>("gradient_tolerance", "", open(0, 1), kRo,
                                        "stop when ||grad J|| <= this * max(1, ||x||)"),
          field<&P::relative_cost_tolerance>(
              "relative_cost_tolerance", "", closedOpen(0, 1), kRo,
              "stop when the cost fell by less than this fraction over 3 iterations"),
          field<&P::max_retries>("max_retries", "", closed(0, 10), kRo,
                                 "extra optimisations when the dense post-check finds a collision"),
          field<&P::retry_collision_gain>("retry_collision_gain", "", closed(1, 100), kRo,
                                          "factor on lambda_c at each retry"),
          field<&P::check_min_step>("check_min_step", "m", openClosed(0, 0.5), kRo,
                                    "smallest step of the dense post-check along the curve"),
          field<&P::hot_start>("hot_start", "", finite(), kRo,
                               "start from the previous cycle's solution shifted to now"),
          field<&P::hot_start_max_deviation>(
              "hot_start_max_deviation", "m", openClosed(0, 100), kDyn,
              "reuse the previous solution only if it passes this close to the robot"),
          field<&P::output_spacing>("output_spacing", "m", closed(0.01, 2), kRo,
                                    "arc-length spacing of the /local_plan poses"),
          field<&P::map_window_radius>(
              "map_window_radius", "m", closed(1, 1000), kRo,
              "half side of the fused map's square window, >= horizon + window_margin + 1"),
          field<&P::map_prob_hit>("map_prob_hit", "", open(0.5, 1), kRo,
                                  "fused map P(occupied | hit)"),
          field<&P::map_prob_miss>("map_prob_miss", "", open(0, 0.5), kRo,
                                   "fused map P(occupied | ray through)"),
          field<&P::map_clamp_min>("map_clamp_min", "", open(0, 0.5), kRo,
                                   "fused map lower probability clamp"),
          field<&P::map_clamp_max>("map_clamp_max", "", open(0.5, 1), kRo,
                                   "fused map upper probability clamp"),
          field<&P::map_point_spacing>("map_point_spacing", "m", openClosed(0, 1), kRo,
                                       "sub-grid of the points kept per map cell, <= "
                                       "astar_resolution"),
          field<&P::map_miss_height_tolerance>(
              "map_miss_height_tolerance", "m", closed(0, 10), kRo,
              "a ray clears a cell only within its hit heights +- this"),
          field<&P::sensor_x>("sensor_x", "m", closed(-100, 100), kRo,
                              "sensor origin in base_link, x"),
          field<&P::sensor_y>("sensor_y", "m", closed(-100, 100), kRo,
                              "sensor origin in base_link, y"),
          field<&P::sensor_z>("sensor_z", "m", closed(-100, 100), kRo,
                              "sensor origin in base_link, z"),
          // Extensions beyond the paper: false gives the paper's form (params/paper_pure.yaml).
          field<&P::rejoin_blend>("rejoin_blend", "", finite(), kRo,
                                  "extension, false = paper: Phi_0 blends from the robot's offset "
                                  "into the task path"),
          field<&P::rejoin_length_per_offset>(
              "rejoin_length_per_offset", "", closed(0.5, 20), kRo,
              "rejoin blend length per metre of offset from the path (the return leg)"),
          field<&P::free_start_acceleration>(
              "free_start_acceleration", "", finite(), kRo,
              "extension, false = paper: the start acceleration is optimised"),
          field<&P::start_from_previous_plan>(
              "start_from_previous_plan", "", finite(), kRo,
              "extension, false = paper: start speed and normal acceleration from the previous "
              "plan"),
          field<&P::start_speed_recovery>(
              "start_speed_recovery", "", finite(), kRo,
              "extension, false = paper: start tangential acceleration towards the path speed"),
          field<&P::start_on_previous_plan>(
              "start_on_previous_plan", "", finite(), kRo,
              "extension, false = paper: within plan_start_max_deviation the plan starts from "
              "the previous plan's state at the robot's closest point, not at the robot"),
          field<&P::plan_start_max_deviation>(
              "plan_start_max_deviation", "m", openClosed(0, 2), kDyn,
              "start_on_previous_plan only while the robot is this close to the previous plan"),
          field<&P::retry_push_anchors>(
              "retry_push_anchors", "", finite(), kRo,
              "extension, false = paper: retries push anchors away along the distance gradient"),
          field<&P::astar_two_tier>(
              "astar_two_tier", "", finite(), kRo,
              "extension, false = paper: A* may enter clearance_margin at a cost in narrow gaps"),
          field<&P::astar_side_hysteresis>(
              "astar_side_hysteresis", "", finite(), kRo,
              "extension, false = paper: A* prefers the previous cycle's detour side"),
          field<&P::brake_before_collision>(
              "brake_before_collision", "", finite(), kRo,
              "extension, false = paper: a collision far ahead brakes before it "
              "(collision_ahead) instead of stopping"),
          field<&P::max_obstacle_points>("max_obstacle_points", "", closed(1, 1e9), kRo,
                                         "most obstacle points the planner accepts per cycle"),
          field<&P::max_path_points>("max_path_points", "", closed(2, 1e9), kRo,
                                     "most task-path points the planner accepts per cycle"),
      }};
  return kSchema;
}

}  // namespace orchard_nav::planner
