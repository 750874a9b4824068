// orchard_nav_track_controller: the track_controller component as its own process.
#include "orchard_nav/components/component_main.hpp"
#include "orchard_nav/components/track_controller_component.hpp"

int main(int argc, char** argv) {
  return orchard_nav::components::runComponent<orchard_nav::components::TrackControllerComponent>(
      argc, argv, "track_controller");
}
