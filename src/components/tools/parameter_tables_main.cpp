// orchard_nav_parameter_tables: the nodes' parameter schemas as Markdown tables, and the checks
// that keep docs/parameters.md and params/<node>.yaml in step with the schemas.
//
//   orchard_nav_parameter_tables                    print the tables
//   orchard_nav_parameter_tables --update DOC       rewrite the generated section of DOC
//   orchard_nav_parameter_tables --check DOC        exit 1 if DOC's section differs
//   orchard_nav_parameter_tables --check-params DIR exit 1 if a DIR/<node>.yaml key is not a
//                                                   schema row, or its value does not fit it
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "orchard_nav/components/parameter_tables.hpp"

namespace {

using orchard_nav::components::NodeParameterTable;

const std::string kBegin =
    "<!-- parameter tables: generated from the schemas by orchard_nav_parameter_tables "
    "--update docs/parameters.md; do not edit by hand -->\n";
const std::string kEnd = "<!-- end of parameter tables -->\n";

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

/// The text between the markers of `doc`; false when they are missing.
bool section(const std::string& doc, std::size_t& begin, std::size_t& end) {
  const auto b = doc.find(kBegin);
  const auto e = doc.find(kEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) return false;
  begin = b + kBegin.size();
  end = e;
  return true;
}

int checkOrUpdateDoc(const std::string& path, const std::string& tables, bool update) {
  std::string doc;
  std::size_t begin = 0, end = 0;
  if (!readFile(path, doc) || !section(doc, begin, end)) {
    std::cerr << path << ": cannot read it, or it lacks the markers\n  " << kBegin << "  " << kEnd;
    return 1;
  }
  const std::string current = doc.substr(begin, end - begin);
  if (current == "\n" + tables) return 0;
  if (update) {
    std::ofstream(path) << doc.substr(0, begin) << "\n" << tables << doc.substr(end);
    std::cout << path << ": parameter tables updated\n";
    return 0;
  }
  std::cerr << path << ": the parameter tables differ from the schemas; run "
            << "orchard_nav_parameter_tables --update " << path << "\nexpected:\n"
            << tables;
  return 1;
}

/// Checks every `ros__parameters` key of `node` (dotted for nested maps) against the table.
int checkNode(const std::string& file, const YAML::Node& node, const std::string& prefix,
              const NodeParameterTable& table) {
  int errors = 0;
  for (const auto& entry : node) {
    const std::string key = prefix + entry.first.as<std::string>();
    if (entry.second.IsMap()) {
      errors += checkNode(file, entry.second, key + ".", table);
      continue;
    }
    const orchard_nav::parameters::FieldSpec* spec = nullptr;
    for (const auto& row : table.rows) {
      if (key == row.spec.name) spec = &row.spec;
    }
    if (spec == nullptr) {
      std::cerr << file << ": " << key << " is not a parameter of " << table.node << "\n";
      ++errors;
      continue;
    }
    try {
      const auto value = orchard_nav::parameters::parse(
          spec->type, key, entry.second.IsScalar() ? entry.second.Scalar() : "<not a scalar>");
      const std::string refusal = spec->refusal(value);
      if (!refusal.empty()) {
        std::cerr << file << ": " << key << ": " << refusal << ", got "
                  << orchard_nav::parameters::format(value) << "\n";
        ++errors;
      }
    } catch (const std::invalid_argument& e) {
      std::cerr << file << ": " << e.what() << "\n";
      ++errors;
    }
  }
  return errors;
}

int checkParams(const std::string& dir, const std::vector<NodeParameterTable>& tables) {
  int errors = 0;
  for (const auto& table : tables) {
    const std::string file = dir + "/" + table.node + ".yaml";
    try {
      const YAML::Node root = YAML::LoadFile(file);
      const YAML::Node parameters = root[table.node]["ros__parameters"];
      if (!parameters.IsMap()) {
        std::cerr << file << ": no " << table.node << ": ros__parameters: map\n";
        ++errors;
        continue;
      }
      errors += checkNode(file, parameters, "", table);
    } catch (const YAML::Exception& e) {
      std::cerr << file << ": " << e.what() << "\n";
      ++errors;
    }
  }
  return errors == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const auto tables = orchard_nav::components::parameterTables();
  const std::string markdown = orchard_nav::components::parameterTablesMarkdown(tables);
  if (argc == 1) {
    std::cout << markdown;
    return 0;
  }
  int status = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--check" || option == "--update") {
      status |= checkOrUpdateDoc(argv[i + 1], markdown, option == "--update");
    } else if (option == "--check-params") {
      status |= checkParams(argv[i + 1], tables);
    } else {
      status = 2;
    }
  }
  if (argc % 2 == 0 || status == 2) {
    std::cerr << "usage: orchard_nav_parameter_tables [--check DOC | --update DOC] "
                 "[--check-params DIR]\n";
    return 2;
  }
  return status;
}
