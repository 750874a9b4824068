#include "orchard_nav/controller/parameters.hpp"

#include <stdexcept>

#include "orchard_nav/controller/parameter_schema.hpp"

namespace orchard_nav::controller {

std::string toString(Mode mode) {
  switch (mode) {
    case Mode::kClippedP2P:
      return "clipped_p2p";
    case Mode::kUnclippedP2P:
      return "unclipped_p2p";
    case Mode::kPurePursuit:
      return "pure_pursuit";
  }
  return "unknown";
}

Mode modeFromString(const std::string& name) {
  if (name == "clipped_p2p") return Mode::kClippedP2P;
  if (name == "unclipped_p2p") return Mode::kUnclippedP2P;
  if (name == "pure_pursuit") return Mode::kPurePursuit;
  throw std::invalid_argument("controller parameter 'mode' = '" + name +
                              "': expected one of clipped_p2p, unclipped_p2p, pure_pursuit");
}

void Parameters::validate() const {
  const auto& schema = parameterSchema();
  schema.validate(*this);  // every row: type, range, the mode's spellings
  schema.require(v_nom <= max_speed, "v_nom", "<= max_speed = " + parameters::format(max_speed),
                 v_nom);
  schema.require(v_align <= max_speed, "v_align", "<= max_speed = " + parameters::format(max_speed),
                 v_align);
  schema.require(v_min <= v_nom, "v_min", "<= v_nom = " + parameters::format(v_nom), v_min);
}

}  // namespace orchard_nav::controller
