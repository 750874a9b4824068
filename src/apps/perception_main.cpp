// orchard_nav_perception: the perception component as its own process.
#include "orchard_nav/components/component_main.hpp"
#include "orchard_nav/components/perception_component.hpp"

int main(int argc, char** argv) {
  return orchard_nav::components::runComponent<orchard_nav::components::PerceptionComponent>(
      argc, argv, "perception");
}
