#include "orchard_nav/components/parameter_tables.hpp"

#include "orchard_nav/components/perception_component.hpp"
#include "orchard_nav/components/planner_component.hpp"
#include "orchard_nav/components/sim_component.hpp"
#include "orchard_nav/components/track_controller_component.hpp"
#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/planner/parameter_schema.hpp"
#include "orchard_nav/ros/layer_parameters.hpp"

namespace orchard_nav::components {
namespace {

template <class Struct>
void append(std::vector<parameters::DocumentedField>& rows,
            const parameters::Schema<Struct>& schema) {
  for (auto& row : schema.documented()) rows.push_back(std::move(row));
}

std::string limits(const parameters::FieldSpec& spec) {
  std::string text;
  if (parameters::isArray(spec.type) && spec.size) {
    text = std::to_string(*spec.size) + " elements, ";
  }
  if (parameters::isArray(spec.type) &&
      (parameters::isNumeric(spec.type) || !spec.choices.empty())) {
    text += "each ";
  }
  if (!spec.choices.empty()) {
    std::string list;
    for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + ("`" + c + "`");
    return text + list;
  }
  if (parameters::isNumeric(spec.type)) return text + spec.range.text();
  return text.empty() ? "" : text.substr(0, text.size() - 2);
}

/// `text` as a Markdown table cell ("|" escaped).
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::vector<NodeParameterTable> parameterTables() {
  std::vector<NodeParameterTable> tables;
  tables.push_back({"planner",
                    {},
                    "",
                    "from the next planning cycle, which starts cold (no hot start) with its "
                    "fused map rebuilt from the latest cloud"});
  append(tables.back().rows, planner::parameterSchema());
  append(tables.back().rows, plannerSettingsSchema());
  tables.push_back({"perception", {}, "", "from the next cloud"});
  append(tables.back().rows, perception::parameterSchema());
  append(tables.back().rows, perception::poseBufferSchema());
  append(tables.back().rows, perceptionSettingsSchema());
  tables.push_back({"track_controller",
                    {},
                    "",
                    "from the next control cycle; the mission, FSM state and a running pause are "
                    "kept (`TrackController::setParameters`)"});
  append(tables.back().rows, controller::parameterSchema());
  append(tables.back().rows, trackControllerSettingsSchema());
  tables.push_back({"sim", {}, "", "from the next physics step (the command watchdog)"});
  append(tables.back().rows, simSettingsSchema());
  return tables;
}

const NodeParameterTable* findTable(const std::vector<NodeParameterTable>& tables,
                                    const std::string& node) {
  for (const auto& table : tables) {
    if (table.node == node) return &table;
  }
  return nullptr;
}

std::string overrideRefusal(const NodeParameterTable& table, const std::string& key,
                            const std::string& text) {
  try {
    if (key == ros::kUseSimTime || key == ros::kStartTypeDescriptionService) {
      parameters::parse(parameters::Type::kBool, key, text);
      return "";
    }
    for (const auto& row : table.rows) {
      if (key != row.spec.name) continue;
      const parameters::Value value = parameters::parse(row.spec.type, key, text);
      const std::string refusal = row.spec.refusal(value);
      return refusal.empty() ? "" : key + ": " + refusal + ", got " + parameters::format(value);
    }
    return key + " is not a parameter of " + table.node;
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

std::string dynamicParametersMarkdown(const std::vector<NodeParameterTable>& tables) {
  std::string text = "| node | dynamic parameters | applied |\n|---|---|---|\n";
  for (const auto& table : tables) {
    std::string names;
    for (const auto& row : table.rows) {
      if (row.spec.dynamic())
        names += (names.empty() ? "`" : ", `") + std::string(row.spec.name) + "`";
    }
    text += "| " + table.node + " | " + (names.empty() ? "none" : names) + " | " +
            (names.empty() ? "—" : cell(table.applied)) + " |\n";
  }
  return text;
}

std::string parameterTablesMarkdown(const std::vector<NodeParameterTable>& tables) {
  std::string text;
  for (const auto& table : tables) {
    text += "### " + table.node + "\n\n";
    if (!table.note.empty()) text += table.note + "\n\n";
    text += "| name | type | default | range / choices | unit | at run time | description |\n";
    text += "|---|---|---|---|---|---|---|\n";
    for (const auto& [spec, value] : table.rows) {
      text += std::string("| `") + spec.name + "` | " + parameters::typeName(spec.type) + " | `" +
              parameters::format(value) + "` | " + limits(spec) + " | " + spec.unit + " | " +
              (spec.dynamic() ? "dynamic" : "read-only") + " | " + cell(spec.description) + " |\n";
    }
    text += "\n";
  }
  return text;
}

}  // namespace orchard_nav::components
