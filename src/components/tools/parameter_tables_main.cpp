// orchard_nav_parameter_tables: the nodes' parameter schemas as Markdown tables, and the checks
// that keep docs/parameters.md and params/<node>.yaml in step with the schemas.
//
//   orchard_nav_parameter_tables                    print the tables
//   orchard_nav_parameter_tables --update DOC       rewrite the generated sections of DOC (the
//                                                   reference tables, the live-tuning table)
//   orchard_nav_parameter_tables --check DOC        exit 1 if one of DOC's sections differs
//   orchard_nav_parameter_tables --check-params DIR exit 1 if a DIR/<node>.yaml key is not a
//                                                   schema row, or its value does not fit it
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "orchard_nav/components/parameter_tables.hpp"
#ifdef ORCHARD_NAV_WITH_BRIDGE
#include "orchard_nav/bridge/bridge_settings.hpp"
#endif

namespace {

using orchard_nav::components::NodeParameterTable;

/// A generated section of the docs: between its two marker lines.
struct Section {
  std::string begin;
  std::string end;
  std::string text;
};

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return true;
}

/// Checks (or, with `update`, rewrites) every section of the doc at `path`.
int checkOrUpdateDoc(const std::string& path, const std::vector<Section>& sections, bool update) {
  std::string doc;
  if (!readFile(path, doc)) {
    std::cerr << path << ": cannot read it\n";
    return 1;
  }
  bool changed = false;
  for (const Section& s : sections) {
    const auto b = doc.find(s.begin);
    const auto e = doc.find(s.end);
    if (b == std::string::npos || e == std::string::npos || e < b) {
      std::cerr << path << ": lacks the markers\n  " << s.begin << "  " << s.end;
      return 1;
    }
    const std::size_t begin = b + s.begin.size();
    if (doc.substr(begin, e - begin) == "\n" + s.text) continue;
    if (!update) {
      std::cerr << path << ": a generated table differs from the schemas; run "
                << "orchard_nav_parameter_tables --update " << path << "\nexpected after\n  "
                << s.begin << ":\n"
                << s.text;
      return 1;
    }
    doc = doc.substr(0, begin) + "\n" + s.text + doc.substr(e);
    changed = true;
  }
  if (changed) {
    std::ofstream(path) << doc;
    std::cout << path << ": parameter tables updated\n";
  }
  return 0;
}

/// A YAML scalar as its text, a sequence of scalars as `[a, b]` (what parameters::parse reads).
std::string text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (!node.IsSequence()) return "<not a scalar or a list>";
  std::string list;
  for (const auto& element : node) {
    list += (list.empty() ? "" : ", ") + (element.IsScalar() ? element.Scalar() : "<not a scalar>");
  }
  return "[" + list + "]";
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
    const std::string refusal = overrideRefusal(table, key, text(entry.second));
    if (!refusal.empty()) {
      std::cerr << file << ": " << refusal << "\n";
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
  auto tables = orchard_nav::components::parameterTables();
#ifdef ORCHARD_NAV_WITH_BRIDGE
  tables.push_back({"bridge", orchard_nav::bridge::bridgeSettingsSchema().documented(), "", ""});
#endif
  const std::string markdown = orchard_nav::components::parameterTablesMarkdown(tables);
  const std::vector<Section> sections = {
      {"<!-- parameter tables: generated from the schemas by orchard_nav_parameter_tables "
       "--update docs/parameters.md; do not edit by hand -->\n",
       "<!-- end of parameter tables -->\n", markdown},
      {"<!-- dynamic parameters: generated from the schemas by orchard_nav_parameter_tables "
       "--update docs/parameters.md; do not edit by hand -->\n",
       "<!-- end of dynamic parameters -->\n",
       orchard_nav::components::dynamicParametersMarkdown(tables)}};
  if (argc == 1) {
    std::cout << markdown;
    return 0;
  }
  int status = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--check" || option == "--update") {
      status |= checkOrUpdateDoc(argv[i + 1], sections, option == "--update");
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
