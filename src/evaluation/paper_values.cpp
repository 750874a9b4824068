#include "orchard_nav/evaluation/paper_values.hpp"

#include <cmath>

namespace orchard_nav::evaluation::paper {

// Controller paper, Table 2, transcribed row by row (MAE, RMSE, Max [m], κmax [rad/m]).
const ControllerRow kControllerTable[kControllerRowCount] = {
    {"straight", 2.0, "clipped_p2p", 0.002100, 0.003468, 0.006000, 0.000000},
    {"straight", 2.0, "unclipped_p2p", 0.002100, 0.003468, 0.006000, 0.000000},
    {"straight", 2.0, "pure_pursuit", 0.002100, 0.003468, 0.006000, 0.000000},
    {"straight", 1.0, "clipped_p2p", 0.002260, 0.003003, 0.005000, 0.000000},
    {"straight", 1.0, "unclipped_p2p", 0.003660, 0.004650, 0.006000, 0.000000},
    {"straight", 1.0, "pure_pursuit", 0.003660, 0.004650, 0.006000, 0.000000},
    {"straight", 0.5, "clipped_p2p", 0.003178, 0.003728, 0.006000, 0.000000},
    {"straight", 0.5, "unclipped_p2p", 0.002033, 0.003466, 0.006000, 0.000000},
    {"straight", 0.5, "pure_pursuit", 0.002033, 0.003466, 0.006000, 0.000000},
    {"curved", 2.0, "clipped_p2p", 0.004472, 0.005501, 0.007343, 0.102500},
    {"curved", 2.0, "unclipped_p2p", 0.047408, 0.058222, 0.076380, 0.168062},
    {"curved", 2.0, "pure_pursuit", 0.091530, 0.112111, 0.139169, 0.102136},
    {"curved", 1.0, "clipped_p2p", 0.009629, 0.014221, 0.023963, 0.077444},
    {"curved", 1.0, "unclipped_p2p", 0.165289, 0.209914, 0.350934, 0.364858},
    {"curved", 1.0, "pure_pursuit", 0.056396, 0.066151, 0.100661, 0.084151},
    {"curved", 0.5, "clipped_p2p", 0.017572, 0.022114, 0.039036, 0.101819},
    {"curved", 0.5, "unclipped_p2p", 0.116687, 0.136883, 0.206604, 0.417904},
    {"curved", 0.5, "pure_pursuit", 0.063639, 0.078085, 0.144804, 0.099748},
    {"zigzag", 2.0, "clipped_p2p", 0.082165, 0.101541, 0.139862, 0.146017},
    {"zigzag", 2.0, "unclipped_p2p", 0.158604, 0.215108, 0.351079, 0.205114},
    {"zigzag", 2.0, "pure_pursuit", 0.085341, 0.117110, 0.192703, 0.013977},
    {"zigzag", 1.0, "clipped_p2p", 0.079030, 0.090481, 0.132780, 0.000000},
    {"zigzag", 1.0, "unclipped_p2p", 0.075050, 0.117253, 0.252388, 0.286894},
    {"zigzag", 1.0, "pure_pursuit", 0.074337, 0.083230, 0.098534, 0.094101},
    {"zigzag", 0.5, "clipped_p2p", 0.049435, 0.063927, 0.106754, 0.000000},
    {"zigzag", 0.5, "unclipped_p2p", 0.142474, 0.161142, 0.241579, 0.300231},
    {"zigzag", 0.5, "pure_pursuit", 0.107549, 0.118562, 0.159331, 0.112070},
};

const ControllerRow* findControllerRow(const std::string& pattern, double spacing,
                                       const std::string& controller) {
  for (const auto& row : kControllerTable) {
    if (pattern == row.pattern && controller == row.controller &&
        std::abs(spacing - row.spacing) < 1e-3) {
      return &row;
    }
  }
  return nullptr;
}

}  // namespace orchard_nav::evaluation::paper
