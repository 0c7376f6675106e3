#include "terraforce/io/scenario.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <sstream>

#include "terraforce/core/error.hpp"

namespace terraforce::io {

namespace {

// One scenario key: how to set it from a YAML scalar and how to print it.
struct Binding {
  std::string key;
  std::string type;                            // for error messages: "a number", "an integer", ...
  std::function<bool(const YAML::Node&)> set;  // false: wrong type
  std::function<std::string()> get;
};

// A number or bool must be a plain scalar: "1e7" (quoted) or !!str 1e7 is a string.
template <typename T>
bool scalar_as(const YAML::Node& n, T& out) {
  if (!n.IsScalar() || n.Tag() != "?") return false;
  try {
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

Binding bind(std::string key, double& x) {
  return {std::move(key), "a number",
          [&x](const YAML::Node& n) {
            double v;
            if (!scalar_as(n, v)) return false;
            x = v;
            return true;
          },
          [&x] { return format_number(x); }};
}

Binding bind(std::string key, int& x) {
  return {std::move(key), "an integer",
          [&x](const YAML::Node& n) {
            long long v;
            if (!scalar_as(n, v) || v < -1000000000LL || v > 1000000000LL) return false;
            x = static_cast<int>(v);
            return true;
          },
          [&x] { return std::to_string(x); }};
}

Binding bind(std::string key, std::uint64_t& x) {
  return {std::move(key), "a non-negative integer",
          [&x](const YAML::Node& n) {
            // yaml-cpp would wrap "-1" around; reject a sign explicitly.
            if (!n.IsScalar() || n.Scalar().find('-') != std::string::npos) return false;
            std::uint64_t v;
            if (!scalar_as(n, v)) return false;
            x = v;
            return true;
          },
          [&x] { return std::to_string(x); }};
}

Binding bind(std::string key, bool& x) {
  return {std::move(key), "true or false",
          [&x](const YAML::Node& n) {
            bool v;
            if (!scalar_as(n, v)) return false;
            x = v;
            return true;
          },
          [&x] { return x ? std::string("true") : std::string("false"); }};
}

template <typename E>
Binding bind_enum(std::string key, E& x, std::vector<std::pair<std::string, E>> names) {
  std::string type = "one of";
  for (const auto& [name, value] : names) type += " " + name;
  return {std::move(key), type,
          [&x, names](const YAML::Node& n) {
            if (!n.IsScalar()) return false;
            for (const auto& [name, value] : names)
              if (n.Scalar() == name) {
                x = value;
                return true;
              }
            return false;
          },
          [&x, names] {
            for (const auto& [name, value] : names)
              if (value == x) return name;
            return std::string("?");
          }};
}

Binding bind_string(std::string key, std::string& x) {
  return {std::move(key), "a string",
          [&x](const YAML::Node& n) {
            if (!n.IsScalar()) return false;
            x = n.Scalar();
            return true;
          },
          [&x] { return x; }};
}

std::vector<Binding> bindings(Scenario& s) {
  auto& soil = s.plant.soil;
  auto& wheel = s.plant.wheel;
  auto& motion = s.plant.motion;
  auto& r = s.robot;
  auto& c = s.controller;
  auto& a = s.controller.aac;
  auto& x = s.experiment;
  using control::ControllerType;
  using control::StiffnessEstimator;
  return {
      bind_string("name", s.name),
      bind_string("description", s.description),
      bind("soil.c1", soil.c1),
      bind("soil.c20", soil.c20),
      bind("soil.c2p", soil.c2p),
      bind("soil.d", soil.d),
      bind("soil.sigma_damp", soil.sigma_damp),
      bind("soil.z_g0", soil.z_g0),
      bind("motion.travel_refresh", motion.travel_refresh),
      bind("motion.l_min", motion.l_min),
      bind("motion.slip_sinkage_k", motion.slip_sinkage_k),
      bind("wheel.radius", wheel.radius),
      bind("wheel.width", wheel.width),
      bind("wheel.grousers.count", wheel.grouser_count),
      bind("wheel.grousers.height", wheel.grouser_height),
      bind("robot.cycle", r.cycle),
      bind("robot.delay_cycles", r.delay_cycles),
      bind("robot.f_n", r.f_n),
      bind("robot.zeta", r.zeta),
      bind("robot.v_max", r.v_max),
      bind("sensor.noise_std", s.sensor.noise_std),
      bind("sensor.bias", s.sensor.bias),
      bind("sensor.seed", s.sensor.seed),
      bind("sensor.lowpass_hz", c.lowpass_hz),
      bind_enum("controller.type", c.type,
                {{"ac", ControllerType::kAc}, {"aac", ControllerType::kAac}}),
      bind("controller.order", c.order),
      bind("controller.A0", c.A0),
      bind("controller.A1", c.A1),
      bind("controller.A2", c.A2),
      bind("controller.derivative_tau", c.derivative_tau),
      bind("controller.max_step", c.max_step),
      bind("controller.max_correction", c.max_correction),
      bind("controller.f_abort", c.f_abort),
      bind("controller.surface_threshold", c.surface_threshold),
      bind("controller.aac.g0", a.g0),
      bind("controller.aac.g1", a.g1),
      bind("controller.aac.v0", a.v0),
      bind("controller.aac.v1", a.v1),
      bind("controller.aac.vm", a.vm),
      bind("controller.aac.gs", a.gs),
      bind("controller.aac.vs", a.vs),
      bind("controller.aac.gh", a.gh),
      bind("controller.aac.vh", a.vh),
      bind("controller.aac.c0", a.c0),
      bind("controller.aac.lambda", a.lambda),
      bind_enum("controller.aac.estimator", a.estimator,
                {{"secant", StiffnessEstimator::kSecant},
                 {"incremental", StiffnessEstimator::kIncremental}}),
      bind("experiment.f_des", x.f_des),
      bind("experiment.h0", x.h0),
      bind("experiment.t_set", x.t_set),
      bind("experiment.t_ramp", x.t_ramp),
      bind("experiment.t_drive", x.t_drive),
      bind("experiment.t_hold", x.t_hold),
      bind("experiment.omega_set", x.omega_set),
      bind("experiment.slip", x.slip),
      bind("experiment.dt", x.dt),
  };
}

// Where each key got its value, for error messages.
using Origins = std::map<std::string, std::string>;

class Loader {
 public:
  explicit Loader(Scenario& s) : bindings_(bindings(s)) {}

  void load_file(const std::filesystem::path& path) {
    file_ = path.string();
    YAML::Node root;
    try {
      root = YAML::LoadFile(file_);
    } catch (const YAML::BadFile&) {
      throw ConfigError(fmt::format("{}: cannot open", file_));
    } catch (const YAML::Exception& e) {
      throw ConfigError(fmt::format("{}:{}: YAML syntax error: {}", file_, e.mark.line + 1, e.msg));
    }
    if (root.IsNull()) return;  // empty file: all defaults
    if (!root.IsMap())
      throw ConfigError(fmt::format("{}:{}: a scenario is a map of sections", file_, line(root)));
    walk(root, "");
  }

  void apply_override(const std::string& kv) {
    const auto eq = kv.find('=');
    const std::string where = fmt::format("--set {}", kv);
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(fmt::format("{}: expected KEY=VALUE", where));
    const std::string key = kv.substr(0, eq);
    Binding* b = find(key);
    if (b == nullptr) throw ConfigError(key, fmt::format("{}: unknown key '{}'", where, key));
    YAML::Node value;
    try {
      value = YAML::Load(kv.substr(eq + 1));
    } catch (const YAML::Exception&) {
      throw ConfigError(key, fmt::format("{}: {} must be {}", where, key, b->type));
    }
    if (!b->set(value))
      throw ConfigError(key, fmt::format("{}: {} must be {}", where, key, b->type));
    origins_[key] = where;
  }

  /// Prefix a validation message with where the offending key was set.
  [[noreturn]] void rethrow(const ConfigError& e) const {
    auto it = origins_.find(e.key());
    if (it == origins_.end() && e.key() == "controller.cycle") it = origins_.find("robot.cycle");
    if (it == origins_.end()) {
      // A constraint between two keys (g0 < g1, cycle a multiple of dt): point at the other
      // key the message names, if that is the one the user set.
      const std::string msg = e.what();
      for (auto o = origins_.begin(); o != origins_.end() && it == origins_.end(); ++o) {
        const auto pos = msg.find(o->first);
        const auto end = pos + o->first.size();
        if (pos != std::string::npos && (end == msg.size() || msg[end] == ' ' || msg[end] == ':'))
          it = o;
      }
    }
    if (it != origins_.end()) throw ConfigError(e.key(), it->second + ": " + e.what());
    if (!file_.empty()) throw ConfigError(e.key(), file_ + ": " + e.what());
    throw e;
  }

  [[nodiscard]] std::vector<std::pair<std::string, std::string>> values() const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& b : bindings_) out.emplace_back(b.key, b.get());
    return out;
  }

 private:
  static int line(const YAML::Node& n) { return n.Mark().line + 1; }

  Binding* find(const std::string& key) {
    for (auto& b : bindings_)
      if (b.key == key) return &b;
    return nullptr;
  }

  bool is_section(const std::string& prefix) const {
    for (const auto& b : bindings_)
      if (b.key.rfind(prefix + ".", 0) == 0) return true;
    return false;
  }

  std::string section_keys(const std::string& prefix) const {
    std::string keys;
    for (const auto& b : bindings_) {
      if (!prefix.empty() && b.key.rfind(prefix + ".", 0) != 0) continue;
      std::string rest = prefix.empty() ? b.key : b.key.substr(prefix.size() + 1);
      rest = rest.substr(0, rest.find('.'));
      if (keys.find(" " + rest + ",") == std::string::npos) keys += " " + rest + ",";
    }
    if (!keys.empty()) keys.pop_back();
    return keys;
  }

  void walk(const YAML::Node& map, const std::string& prefix) {
    for (const auto& kv : map) {
      if (!kv.first.IsScalar())
        throw ConfigError(fmt::format("{}:{}: keys must be names", file_, line(kv.first)));
      const std::string name = kv.first.as<std::string>();
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      const YAML::Node& value = kv.second;
      const std::string at = fmt::format("{}:{}", file_, line(kv.first));
      if (auto seen = origins_.find(key); seen != origins_.end())
        throw ConfigError(key, fmt::format("{}: {} given twice (first at {})", at, key, seen->second));
      if (Binding* b = find(key)) {
        if (!b->set(value))
          throw ConfigError(key, fmt::format("{}: {} must be {}", at, key, b->type));
        origins_[key] = at;
      } else if (is_section(key)) {
        if (!value.IsMap())
          throw ConfigError(
              key, fmt::format("{}: {} is a section (keys:{})", at, key, section_keys(key)));
        walk(value, key);
      } else {
        throw ConfigError(key, fmt::format("{}: unknown key '{}' (known here:{})", at, key,
                                           section_keys(prefix)));
      }
    }
  }

  std::vector<Binding> bindings_;
  std::string file_;
  Origins origins_;
};

// A name becomes a directory name in results: letters, digits, '_', '-', '.'; no leading '.'.
bool safe_name(const std::string& name) {
  if (name.empty() || name.front() == '.') return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

std::string sanitized(std::string name) {
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  if (name.empty() || name.front() == '.') name.insert(name.begin(), '_');
  return name;
}

Scenario finish(Scenario& s, Loader& loader, const std::vector<std::string>& overrides) {
  for (const auto& kv : overrides) loader.apply_override(kv);
  if (!safe_name(s.name))
    loader.rethrow(ConfigError("name", "name = '" + s.name +
                                           "': must be letters, digits, '_', '-' or '.' and not "
                                           "start with '.' (it names the results directory)"));
  s.controller.cycle = s.robot.cycle;  // the controller runs at the RSI cycle
  try {
    validate(s);
  } catch (const ConfigError& e) {
    loader.rethrow(e);
  }
  return s;
}

}  // namespace

void validate(const Scenario& s) {
  if (auto v = sim::check(s)) throw ConfigError(v->key, v->message);
}

Scenario load_scenario(const std::filesystem::path& path,
                       const std::vector<std::string>& overrides) {
  Scenario s;
  s.name = sanitized(path.stem().string());
  Loader loader(s);
  loader.load_file(path);
  return finish(s, loader, overrides);
}

Scenario default_scenario(const std::vector<std::string>& overrides) {
  Scenario s;
  s.name = "default";
  Loader loader(s);
  return finish(s, loader, overrides);
}

std::string to_yaml(const Scenario& scenario) {
  Scenario copy = scenario;
  Loader loader(copy);
  std::string out;
  std::string section;
  for (const auto& [key, value] : loader.values()) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      YAML::Emitter quoted;
      quoted << YAML::DoubleQuoted << value;
      out += fmt::format("{}: {}\n", key, quoted.c_str());
      continue;
    }
    const std::string sec = key.substr(0, dot);
    if (sec != section) {
      out += sec + ":\n";
      section = sec;
    }
    out += fmt::format("  {}: {}\n", key.substr(dot + 1), value);
  }
  return out;
}

std::vector<std::string> scenario_keys() {
  Scenario s;
  std::vector<std::string> keys;
  for (const auto& b : bindings(s)) keys.push_back(b.key);
  return keys;
}

}  // namespace terraforce::io
