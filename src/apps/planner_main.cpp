// orchard_nav_planner: the planner component as its own process.
#include "orchard_nav/components/component_main.hpp"
#include "orchard_nav/components/planner_component.hpp"

int main(int argc, char** argv) {
  return orchard_nav::components::runComponent<orchard_nav::components::PlannerComponent>(
      argc, argv, "planner");
}
