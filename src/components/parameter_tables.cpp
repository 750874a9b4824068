#include "orchard_nav/components/parameter_tables.hpp"

#include "orchard_nav/components/perception_component.hpp"
#include "orchard_nav/components/planner_component.hpp"
#include "orchard_nav/components/track_controller_component.hpp"
#include "orchard_nav/controller/parameter_schema.hpp"
#include "orchard_nav/perception/parameter_schema.hpp"
#include "orchard_nav/planner/parameter_schema.hpp"

namespace orchard_nav::components {
namespace {

template <class Struct>
void append(std::vector<parameters::DocumentedField>& rows,
            const parameters::Schema<Struct>& schema) {
  for (auto& row : schema.documented()) rows.push_back(std::move(row));
}

std::string limits(const parameters::FieldSpec& spec) {
  if (!spec.choices.empty()) {
    std::string text;
    for (const auto& c : spec.choices) text += (text.empty() ? "" : ", ") + ("`" + c + "`");
    return text;
  }
  if (spec.type == parameters::Type::kInteger || spec.type == parameters::Type::kDouble) {
    return spec.range.text();
  }
  return "";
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
  tables.push_back({"planner", {}, ""});
  append(tables.back().rows, planner::parameterSchema());
  append(tables.back().rows, plannerSettingsSchema());
  tables.push_back({"perception", {}, ""});
  append(tables.back().rows, perception::parameterSchema());
  append(tables.back().rows, perception::poseBufferSchema());
  append(tables.back().rows, perceptionSettingsSchema());
  tables.push_back({"track_controller", {}, ""});
  append(tables.back().rows, controller::parameterSchema());
  append(tables.back().rows, trackControllerSettingsSchema());
  return tables;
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
