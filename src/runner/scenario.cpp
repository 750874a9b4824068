#include "orchard_nav/runner/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "orchard_nav/sim/sim_yaml.hpp"

namespace orchard_nav::runner {
namespace {

// Strict access to one YAML map: every read key is remembered so that the rest can be
// reported as unknown; every message is "<file>: <path>: ...".
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(path_, "expected a map");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::invalid_argument(file_ + ": " + key + ": " + what);
  }
  std::string keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  bool has(const std::string& key) {
    seen_.insert(key);
    return node_ && node_.IsMap() && node_[key] && !node_[key].IsNull();
  }
  YAML::Node raw(const std::string& key) {
    seen_.insert(key);
    return node_ && node_.IsMap() ? node_[key] : YAML::Node();
  }
  const std::string& file() const { return file_; }

  double number(const std::string& key, double fallback, double lo, double hi,
                bool lo_open = false) {
    if (!has(key)) return fallback;
    const double v = toNumber(node_[key], keyPath(key));
    if (!(v >= lo && v <= hi) || (lo_open && v == lo)) {
      std::ostringstream range;
      range << "expected a number in " << (lo_open ? "(" : "[") << lo << ", " << hi << "], got "
            << v;
      fail(keyPath(key), range.str());
    }
    return v;
  }
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) {
    if (!has(key)) return fallback;
    const std::int64_t v = toInteger(node_[key], keyPath(key));
    if (v < lo || v > hi) {
      fail(keyPath(key), "expected an integer in [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "], got " + std::to_string(v));
    }
    return v;
  }
  std::string text(const std::string& key, const std::string& fallback,
                   const std::vector<std::string>& allowed = {}) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar()) fail(keyPath(key), "expected a string");
    const std::string v = n.Scalar();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      fail(keyPath(key), "expected one of " + join(allowed) + ", got '" + v + "'");
    }
    return v;
  }
  bool flag(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false")) {
      fail(keyPath(key), "expected true or false");
    }
    return n.Scalar() == "true";
  }
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              double lo_open, double hi) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() == 0)
      fail(keyPath(key), "expected a non-empty list of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string where = keyPath(key) + "[" + std::to_string(i) + "]";
      const double v = toNumber(n[i], where);
      if (!(v > lo_open && v <= hi))
        fail(where, "expected a number in (" + fmt(lo_open) + ", " + fmt(hi) + "]");
      out.push_back(v);
    }
    return out;
  }
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback,
                                 const std::vector<std::string>& allowed) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsSequence() || n.size() == 0)
      fail(keyPath(key), "expected a non-empty list of strings");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string where = keyPath(key) + "[" + std::to_string(i) + "]";
      if (!n[i].IsScalar()) fail(where, "expected a string");
      if (std::find(allowed.begin(), allowed.end(), n[i].Scalar()) == allowed.end()) {
        fail(where, "expected one of " + join(allowed) + ", got '" + n[i].Scalar() + "'");
      }
      out.push_back(n[i].Scalar());
    }
    return out;
  }
  /// Every key of the map must have been read.
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (seen_.count(key) == 0) {
        std::vector<std::string> known(seen_.begin(), seen_.end());
        fail(keyPath(key), "unknown key (expected one of " + join(known) + ")");
      }
    }
  }

  double toNumber(const YAML::Node& n, const std::string& where) const {
    if (n.IsScalar()) {
      try {
        const double v = n.as<double>();
        if (std::isfinite(v)) return v;
      } catch (const YAML::Exception&) {
      }
    }
    fail(where, "expected a number, got " + describe(n));
  }
  std::int64_t toInteger(const YAML::Node& n, const std::string& where) const {
    if (n.IsScalar()) {
      try {
        return n.as<std::int64_t>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(where, "expected an integer, got " + describe(n));
  }

  static std::string join(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
    return out;
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  static std::string describe(const YAML::Node& n) {
    if (n.IsScalar()) return "'" + n.Scalar() + "'";
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a map";
    return "nothing";
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> seen_;
};

const std::vector<std::string> kNodeNames{"sim", "perception", "planner", "track_controller"};

// A parameter value as a `-p key:=value` string: a scalar as written, a list of scalars as
// "[a, b]" (parsed as YAML by the node, as ros2 run does).
std::string parameterValue(const MapReader& reader, const YAML::Node& n, const std::string& where) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) reader.fail(where, "expected a scalar or a list of scalars");
      out += (i ? ", " : "") + n[i].Scalar();
    }
    return out + "]";
  }
  reader.fail(where, "expected a scalar or a list of scalars");
}

// A `nodes:` section (`path` is its key path, "nodes" or "variants[k].nodes") into `out`.
void readNodeSection(const YAML::Node& node, const std::string& file, const std::string& path,
                     NodeOverrides& out) {
  MapReader nodes(node, file, path);
  for (const auto& name : kNodeNames) {
    const YAML::Node section = nodes.raw(name);
    if (!section || section.IsNull()) continue;
    if (!section.IsMap()) nodes.fail(path + "." + name, "expected a map of parameter: value");
    auto& list = out[name];
    for (const auto& kv : section) {
      const std::string key = kv.first.Scalar();
      const std::string where = path + "." + name + "." + key;
      // The runner sets these per trial; a value in the file would be silently overridden.
      static const std::set<std::string> owned{"use_sim_time", "world_file",       "seed",
                                               "world_seed",   "real_time_factor", "initial_pose"};
      if (owned.count(key) != 0) {
        nodes.fail(where, "set by the runner from the scenario's top-level keys; remove it");
      }
      list.emplace_back(key, parameterValue(nodes, kv.second, where));
    }
  }
  nodes.finish();
}

void readVariants(MapReader& top, Scenario& s) {
  if (!top.has("variants")) return;
  const YAML::Node list = top.raw("variants");
  if (!list.IsSequence() || list.size() == 0) {
    top.fail("variants", "expected a non-empty list of {name, nodes, checked}");
  }
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string path = "variants[" + std::to_string(k) + "]";
    MapReader v(list[k], s.file, path);
    ScenarioVariant variant;
    variant.name = v.text("name", "");
    const bool simple = !variant.name.empty() &&
                        variant.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") ==
                            std::string::npos;
    if (!simple) v.fail(path + ".name", "expected a name of [a-z0-9_] (it names the folders)");
    for (const auto& other : s.variants) {
      if (other.name == variant.name) v.fail(path + ".name", "'" + variant.name + "' twice");
    }
    variant.checked = v.flag("checked", true);
    readNodeSection(v.raw("nodes"), s.file, path + ".nodes", variant.node_parameters);
    v.finish();
    s.variants.push_back(std::move(variant));
  }
}

void readAvoidance(MapReader& top, Scenario& s) {
  MapReader task(top.raw("task"), s.file, "task");
  if (task.has("start")) {
    const YAML::Node start = task.raw("start");
    if (!start.IsSequence() || start.size() != 2) task.fail("task.start", "expected [x, y]");
    s.task.start_x = task.toNumber(start[0], "task.start[0]");
    s.task.start_y = task.toNumber(start[1], "task.start[1]");
  }
  s.task.length = task.number("length", s.task.length, 0.0, 1000.0, true);
  s.task.speed = task.number("speed", s.task.speed, 0.0, 2.0, true);
  s.task.spacing = task.number("spacing", s.task.spacing, 0.0, 10.0, true);
  task.finish();
}

void readPatterns(MapReader& top, Scenario& s) {
  MapReader m(top.raw("patterns"), s.file, "patterns");
  s.matrix.patterns = m.texts("names", s.matrix.patterns, {"straight", "curved", "zigzag"});
  s.matrix.spacings = m.numbers("spacings", s.matrix.spacings, 0.0, 10.0);
  s.matrix.controllers = m.texts("controllers", s.matrix.controllers,
                                 {"clipped_p2p", "unclipped_p2p", "pure_pursuit"});
  s.matrix.speed = m.number("speed", s.matrix.speed, 0.0, 2.0, true);
  if (m.has("conditions")) {
    const YAML::Node list = m.raw("conditions");
    if (!list.IsSequence() || list.size() == 0) {
      m.fail("patterns.conditions", "expected a non-empty list of maps");
    }
    s.matrix.conditions.clear();
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string where = "patterns.conditions[" + std::to_string(i) + "]";
      MapReader c(list[i], s.file, where);
      if (!list[i].IsMap()) c.fail(where, "expected a map");
      PatternCondition condition;
      if (!c.has("name")) c.fail(where + ".name", "missing");
      condition.name = c.text("name", "");
      const bool label =
          !condition.name.empty() &&
          std::all_of(condition.name.begin(), condition.name.end(), [](char ch) {
            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
          });
      if (!label) c.fail(where + ".name", "expected letters, digits, '_' or '-'");
      for (const auto& other : s.matrix.conditions) {
        if (other.name == condition.name) c.fail(where + ".name", "used twice");
      }
      condition.localisation_profile = c.text("localisation_profile", "", {"gnss", "rtk"});
      condition.min_turning_radius = c.number("min_turning_radius", 0.0, 0.0, 1000.0, true);
      c.finish();
      s.matrix.conditions.push_back(condition);
    }
  }
  m.finish();
}

}  // namespace

std::string toString(ScenarioKind kind) {
  return kind == ScenarioKind::kOrchardAvoidance ? "orchard_avoidance" : "waypoint_patterns";
}

Scenario parseScenario(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(file + ": YAML syntax error at line " +
                                std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw std::invalid_argument(file + ": expected a map at the top level");
  Scenario s;
  s.file = file;
  MapReader top(root, file, "");
  if (!top.has("kind")) top.fail("kind", "missing (orchard_avoidance or waypoint_patterns)");
  s.kind = top.text("kind", "", {"orchard_avoidance", "waypoint_patterns"}) == "orchard_avoidance"
               ? ScenarioKind::kOrchardAvoidance
               : ScenarioKind::kWaypointPatterns;
  s.name = top.text("name", std::filesystem::path(file).stem().string());
  s.trials = static_cast<int>(top.integer("trials", s.trials, 1, 1000));
  if (top.has("seeds")) {
    const YAML::Node seeds = top.raw("seeds");
    if (seeds.IsSequence()) {
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        const auto v = top.toInteger(seeds[i], "seeds[" + std::to_string(i) + "]");
        if (v < 0) top.fail("seeds[" + std::to_string(i) + "]", "expected an integer >= 0");
        s.seeds.push_back(v);
      }
      if (s.seeds.size() < static_cast<std::size_t>(s.trials)) {
        top.fail("seeds", "lists " + std::to_string(s.seeds.size()) + " seeds for " +
                              std::to_string(s.trials) + " trials");
      }
    } else {
      const std::int64_t first = top.integer("seeds", 1, 0, INT32_MAX);
      for (int k = 0; k < s.trials; ++k) s.seeds.push_back(first + k);
    }
  } else {
    for (int k = 0; k < s.trials; ++k) s.seeds.push_back(1 + k);
  }
  s.world_seed = top.integer("world_seed", s.world_seed, 0, INT32_MAX);
  s.real_time_factor = top.number("real_time_factor", s.real_time_factor, 0.0, 100.0, true);
  s.timeout = top.number("timeout", s.timeout, 0.0, 86400.0, true);
  s.startup_timeout = top.number("startup_timeout", s.startup_timeout, 0.0, 600.0, true);
  s.goal_tolerance = top.number("goal_tolerance", s.goal_tolerance, 0.0, 10.0, true);
  {
    MapReader robot(top.raw("robot"), file, "robot");
    s.robot_length = robot.number("length", s.robot_length, 0.0, 10.0, true);
    s.robot_width = robot.number("width", s.robot_width, 0.0, 10.0, true);
    robot.finish();
  }
  const std::string source = top.text("obstacle_source", "auto", {"auto", "perception", "oracle"});
  s.obstacle_source = source == "perception" ? ObstacleSource::kPerception
                      : source == "oracle"   ? ObstacleSource::kOracle
                                             : ObstacleSource::kAuto;

  // The world goes to the sim as is; the sim core's strict loader checks it here already.
  s.world_yaml = top.raw("world");
  s.sim_yaml = top.raw("sim");
  try {
    s.world = sim::worldDescriptionFromYaml(s.world_yaml, "world");
    sim::simulatorParametersFromYaml(s.sim_yaml, "sim");
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": " + e.what());
  }
  if (s.sim_yaml && s.sim_yaml.IsMap() && s.sim_yaml["vehicle"] &&
      (s.sim_yaml["vehicle"]["length"] || s.sim_yaml["vehicle"]["width"])) {
    top.fail("sim.vehicle.length/width",
             "set the footprint with robot.length/width (it goes to the sim, the planner and the "
             "evaluation)");
  }
  s.row_half_width = 0.5 * s.world.rows.spacing;
  {
    MapReader ev(top.raw("evaluation"), file, "evaluation");
    s.row_half_width = ev.number("row_half_width", s.row_half_width, 0.0, 100.0, true);
    s.deviation_threshold =
        ev.number("deviation_threshold", s.deviation_threshold, 0.0, 10.0, true);
    s.merge_gap = ev.number("merge_gap", s.merge_gap, 0.0, 100.0);
    s.checks.min_safety_margin =
        ev.number("min_safety_margin", s.checks.min_safety_margin, -100.0, 100.0);
    s.checks.return_tolerance =
        ev.number("return_tolerance", s.checks.return_tolerance, 0.0, 100.0, true);
    s.checks.kappa_max = ev.number("kappa_max", s.checks.kappa_max, 0.0, 1000.0, true);
    ev.finish();
  }
  {
    MapReader recording(top.raw("recording"), file, "recording");
    s.lidar_record_every =
        static_cast<int>(recording.integer("lidar_every", s.lidar_record_every, 1, 1000000));
    recording.finish();
  }
  if (s.kind == ScenarioKind::kOrchardAvoidance) {
    readAvoidance(top, s);
    if (top.has("patterns")) top.fail("patterns", "only for kind waypoint_patterns");
  } else {
    readPatterns(top, s);
    if (top.has("task")) top.fail("task", "only for kind orchard_avoidance");
  }
  readNodeSection(top.raw("nodes"), file, "nodes", s.node_parameters);
  if (s.kind == ScenarioKind::kOrchardAvoidance) {
    readVariants(top, s);
  } else if (top.has("variants")) {
    top.fail("variants", "only for kind orchard_avoidance");
  }
  if (s.kind == ScenarioKind::kWaypointPatterns) {
    for (const char* name : {"perception", "planner"}) {
      if (s.node_parameters.count(name) != 0) {
        top.fail(std::string("nodes.") + name, "waypoint_patterns runs no " + std::string(name));
      }
    }
  }
  top.finish();
  return s;
}

Scenario loadScenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path);
}

std::int64_t trialSeed(const Scenario& s, int trial) {
  if (s.seeds.empty()) throw std::invalid_argument(s.file + ": scenario has no seeds");
  if (trial < static_cast<int>(s.seeds.size())) return s.seeds[trial];
  return s.seeds.back() + (trial - static_cast<int>(s.seeds.size()) + 1);
}

}  // namespace orchard_nav::runner
