// orchard_nav_msggen [--dds-names] OUT_DIR: writes OUT_DIR/<pkg>/<msg|srv>/<Name>.idl for every
// embedded interface definition that has DDS code, the first step of the message build
// (.msg → IDL → fastddsgen), as rosidl_adapter does for ROS 2 packages.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "orchard_nav/msgs/type_registry.hpp"

int main(int argc, char** argv) {
  const bool dds_names = argc == 3 && std::string(argv[1]) == "--dds-names";
  if (argc != 2 && !dds_names) {
    std::cerr << "usage: orchard_nav_msggen [--dds-names] OUT_DIR\n"
                 "  --dds-names: IDL that registers ROS 2 wire names with any IDL compiler\n";
    return 2;
  }
  const std::filesystem::path out_dir = argv[argc - 1];
  try {
    const auto& registry = orchard_nav::msgs::builtinTypes();
    for (const std::string& name : registry.messageNames()) {
      if (name.rfind("service_msgs/", 0) == 0) continue;  // only needed for service hashes
      const std::filesystem::path file = out_dir / (name + ".idl");
      std::filesystem::create_directories(file.parent_path());
      const std::string idl = registry.idl(name, dds_names);
      std::ifstream existing(file);
      const std::string old((std::istreambuf_iterator<char>(existing)), {});
      if (old == idl) continue;  // keep timestamps so fastddsgen reruns only on change
      // Write and rename, so that no reader ever sees a half-written file.
      const std::filesystem::path tmp = file.string() + ".tmp";
      std::ofstream(tmp) << idl;
      std::filesystem::rename(tmp, file);
    }
  } catch (const std::exception& e) {
    std::cerr << "orchard_nav_msggen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
