// orchard_nav_bridge: the Foxglove WebSocket bridge and mission page server as its own process.
#include "orchard_nav/bridge/bridge_node.hpp"
#include "orchard_nav/components/component_main.hpp"

int main(int argc, char** argv) {
  return orchard_nav::components::runComponent<orchard_nav::bridge::BridgeNode>(argc, argv,
                                                                                "bridge");
}
