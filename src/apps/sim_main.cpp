// orchard_nav_sim: the orchard simulator node, the /clock source (see sim_component.hpp).
#include "orchard_nav/components/component_main.hpp"
#include "orchard_nav/components/sim_component.hpp"

int main(int argc, char** argv) {
  return orchard_nav::components::runComponent<orchard_nav::components::SimComponent>(argc, argv,
                                                                                      "sim");
}
