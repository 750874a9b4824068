// The track controller's parameter table. To add a parameter: a member with its default and doc
// comment in controller/parameters.hpp, one row here; the node declares it, describe_parameters
// serves it, and docs/parameters.md gets its row from `orchard_nav_parameter_tables --update`.
// Cross-field rules (v_min <= v_nom <= max_speed, ...) are in Parameters::validate().
#include "orchard_nav/controller/parameter_schema.hpp"

#include <cmath>

namespace orchard_nav::controller {

const parameters::Schema<Parameters>& parameterSchema() {
  using namespace orchard_nav::parameters;
  using P = Parameters;
  constexpr auto kRo = Mutability::kReadOnly;
  constexpr auto kDyn = Mutability::kDynamic;
  static const Schema<P> kSchema{
      "controller",
      {
          field<&P::control_rate_hz>("rate_hz", "Hz", openClosed(0, 1000), kRo,
                                     "control and /cmd_vel rate"),
          field<&P::v_nom>("v_nom", "m/s", openClosed(0, 10), kDyn,
                           "nominal speed, for pauses without a moving predecessor, <= max_speed"),
          field<&P::v_align>("v_align", "m/s", openClosed(0, 10), kDyn,
                             "forward speed while aligning, <= max_speed"),
          field<&P::v_min>("v_min", "m/s", openClosed(0, 10), kDyn,
                           "speed reached at a stop after slowing, <= v_nom"),
          field<&P::max_speed>("max_speed", "m/s", openClosed(0, 10), kDyn,
                               "cap on every commanded speed"),
          field<&P::reach_radius>("reach_radius", "m", openClosed(0, 10), kDyn,
                                  "eps_d, a waypoint closer than this is reached"),
          field<&P::heading_tolerance>("heading_tolerance", "rad", open(0, M_PI), kDyn,
                                       "eps_theta, Goto/Align switch on |heading error|"),
          field<&P::distance_regularizer>("distance_regularizer", "m", openClosed(0, 10), kDyn,
                                          "eps in kappa = dtheta / max(d, eps)"),
          field<&P::min_turning_radius>("min_turning_radius", "m", openClosed(0, 1000), kDyn,
                                        "R_min, kappa_max = 1 / R_min"),
          field<&P::tangent_blending_radius>(
              "tangent_blending_radius", "m", closed(0, 100), kDyn,
              "aim point slides along the path tangent inside this radius, 0 = off"),
          field<&P::goal_slowdown_distance>(
              "goal_slowdown_distance", "m", closed(0, 100), kDyn,
              "slow linearly to v_min over this distance before a stop, 0 = off"),
          field<&P::align_on_arc>("align_on_arc", "", finite(), kDyn,
                                  "Align turns at least on the arc through the waypoint and, "
                                  "clipped, straight while it is inside the tightest turn"),
          field<&P::finish_abeam>("finish_abeam", "", finite(), kDyn,
                                  "the last waypoint finishes when abeam (heading held inside "
                                  "reach_radius), else on entering reach_radius"),
          field<&P::pause_duration>("pause_duration", "s", closed(0, 3600), kDyn,
                                    "time at rest at a zero-speed waypoint"),
          field<&P::lookahead_distance>("lookahead_distance", "m", openClosed(0, 100), kDyn,
                                        "Pure Pursuit lookahead L (pure_pursuit mode only)"),
          field<&P::aim_distance>(
              "aim_distance", "m", zeroOr(closed(0.05, 100)), kDyn,
              "P2P laws aim at the path point this far ahead, 0 = at the waypoint (paper)"),
          modeField<&P::mode>("mode", kRo, "steering law of /waypoints missions"),
          field<&P::resample_spacing>("resample_spacing", "m", zeroOr(closed(0.01, 100)), kRo,
                                      "densify missions to this waypoint spacing, 0 = off"),
          field<&P::autostart>("autostart", "", finite(), kRo,
                               "drive a new trajectory at once (else wait for ~/start)"),
      }};
  return kSchema;
}

}  // namespace orchard_nav::controller
