#include "core/io/network_file.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "core/io/yaml_reader.hpp"

namespace holzer {

using namespace io_detail;  // NOLINT: the shared YAML reading helpers

bool IsNetworkText(const std::string& yaml_text) {
  try {
    const YAML::Node doc = YAML::Load(yaml_text);
    return doc.IsMap() && doc["kind"] && doc["kind"].IsScalar() &&
           doc["kind"].Scalar() == "network";
  } catch (const YAML::Exception&) {
    return false;
  }
}

namespace {

double Optional(const MapView& map, const std::string& key, double fallback) {
  return map.Has(key) ? map.Number(key) : fallback;
}

Network<double> BuildNetwork(const Source& source, const YAML::Node& root,
                             const std::string& source_name) {
  const MapView top(source, root, Where{}, "a mapping of model keys");
  top.CheckKeys({"holzer", "kind", "name", "units", "solve", "nodes", "members", "bodies",
                 "springs", "dampers", "tails", "supports", "actuators", "sensors", "controllers"},
                "at the top of a network file");
  CheckVersionAndKind(source, top, "network");
  Network<double> net;
  net.name = top.Has("name") ? top.Name("name", "a model name")
                             : std::filesystem::path(source_name).stem().string();
  if (top.Has("units")) {
    const MapView units(source, top.Get("units"), top.ValueWhere("units"),
                        "a mapping of units (length, mass, time, force)");
    units.CheckKeys({"length", "mass", "time", "force"}, "in units");
    for (const char* q : {"length", "mass", "time", "force"})
      if (units.Has(q))
        net.units += (net.units.empty() ? "" : ", ") + std::string(q) + ": " +
                     units.String(q, "a unit name");
  }
  // A list of node DOF names (ux, uy, uz, rx, ry, rz) as flags.
  auto dof_list = [&](const MapView& map, const char* key) {
    std::array<bool, 6> flags{};
    const YAML::Node list = map.Get(key);
    if (!list.IsSequence())
      source.Fail(map.ValueWhere(key),
                  "expected a list of ux, uy, uz, rx, ry, rz, got " + Describe(list));
    for (size_t k = 0; k < list.size(); ++k) {
      const YAML::Node d = list[k];
      const auto* it =
          d.IsScalar() ? std::find(std::begin(kNodeDofNames), std::end(kNodeDofNames), d.Scalar())
                       : std::end(kNodeDofNames);
      if (it == std::end(kNodeDofNames))
        source.Fail(map.ValueWhere(key),
                    "expected DOF names among ux, uy, uz, rx, ry, rz, got " + Describe(d));
      flags[it - std::begin(kNodeDofNames)] = true;
    }
    return flags;
  };
  if (top.Has("solve")) {
    net.solved = dof_list(top, "solve");
    if (net.solved == std::array<bool, 6>{})
      source.Fail(top.ValueWhere("solve"), "expected at least one DOF to solve, got none");
  }
  // In a plane network a member gives the properties of its solved motions only.
  const bool plane = net.solved != kAllNodeDofs;
  std::map<std::string, Where> where_of;  // item name -> where it is, for Validate's verdict
  auto claim = [&](const MapView& item, const char* what) {
    const std::string name = item.Name("name", std::string("a ") + what + " name");
    if (where_of.count(name))
      source.Fail(item.ValueWhere("name"), std::string("expected a unique name, got '") + name +
                                               "' again (names are shared by members, bodies, "
                                               "springs and nodes)");
    where_of[name] = item.where();
    return name;
  };
  for (const char* k : {"nodes", "members"})
    if (!top.Has(k)) top.Missing(k, "a network needs nodes with positions and members");
  const Where node_list = top.ValueWhere("nodes");
  const std::vector<YAML::Node> nodes = ListOf(source, top, "nodes", "nodes");
  for (size_t i = 0; i < nodes.size(); ++i) {
    const MapView item(source, nodes[i], ItemWhere(node_list, nodes[i], i, "nodes"),
                       "a node (a mapping with name, x, y, z)");
    item.CheckKeys({"name", "x", "y", "z"}, "for a node");
    for (const char* k : {"name", "x", "y", "z"})
      if (!item.Has(k)) item.Missing(k, "every node has a name and a position x, y, z");
    net.nodes.push_back({claim(item, "node"),
                         Eigen::Vector3d(item.Number("x"), item.Number("y"), item.Number("z"))});
  }
  auto node_index = [&](const MapView& item, const std::string& key) {
    const std::string name = item.Name(key, "a node name");
    const int i = net.FindNode(name);
    if (i < 0) {
      std::vector<std::string> names;
      for (const auto& n : net.nodes) names.push_back(n.name);
      source.Fail(item.ValueWhere(key),
                  "expected one of the nodes " + JoinNames(names) + ", got '" + name + "'");
    }
    return i;
  };
  // A member's or tail's section: every property key, absent ones 0.
  auto section_of = [&](const MapView& item) {
    Section<double> s{};
    const std::pair<const char*, double*> keys[] = {
        {"EA", &s.EA},           {"GJ", &s.GJ},        {"EIx", &s.EIx},
        {"EIy", &s.EIy},         {"m", &s.m},          {"Ip", &s.Ip},
        {"F0", &s.F0},           {"kGAx", &s.kGAx},    {"kGAy", &s.kGAy},
        {"rIx", &s.rIx},         {"rIy", &s.rIy},      {"phi_a", &s.phi_a},
        {"omega_a", &s.omega_a}, {"phi_t", &s.phi_t},  {"omega_t", &s.omega_t},
        {"kx", &s.kx},           {"ky", &s.ky},        {"kz", &s.kz},
        {"krz", &s.krz},         {"Gx", &s.Gx},        {"Gy", &s.Gy},
        {"cx", &s.cx},           {"cy", &s.cy},        {"cz", &s.cz},
        {"crz", &s.crz},         {"eta", &s.eta},      {"gamma", &s.gamma},
        {"zeta_a", &s.zeta_a},   {"zeta_t", &s.zeta_t}};
    for (const auto& [key, field] : keys) *field = Optional(item, key, 0.0);
    return s;
  };
  // The reference vector: given, or global x (global y for an axis along x).
  auto ref_of = [&](const MapView& item, const Eigen::Vector3d& axis) -> Eigen::Vector3d {
    if (item.Has("ref")) return Vector(source, item, "ref");
    const bool along_x = std::abs(axis.normalized().x()) > 0.999;
    return along_x ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  };
  const Where member_list = top.ValueWhere("members");
  const std::vector<YAML::Node> members = ListOf(source, top, "members", "members");
  if (members.empty()) source.Fail(member_list, "expected at least one member, got none");
  const std::vector<std::string> section = {"EA", "GJ", "EIx", "EIy", "m", "Ip"};
  std::vector<std::string> required = {"name", "from", "to"};
  if (!plane) required.insert(required.end(), section.begin(), section.end());
  for (size_t i = 0; i < members.size(); ++i) {
    const MapView item(source, members[i], ItemWhere(member_list, members[i], i, "members"),
                       "a member (a mapping)");
    std::vector<std::string> allowed = {"name", "from", "to"};
    allowed.insert(allowed.end(), section.begin(), section.end());
    for (const char* k :
         {"ref",     "offset_from", "offset_to", "F0",  "kGAx", "kGAy",  "rIx",    "rIy",   "phi_a",
          "omega_a", "phi_t",       "omega_t",   "kx",  "ky",   "kz",    "krz",    "Gx",    "Gy",
          "cx",      "cy",          "cz",        "crz", "eta",  "gamma", "zeta_a", "zeta_t"})
      allowed.push_back(k);
    item.CheckKeys(allowed, "for a network member");
    for (const std::string& k : required)
      if (!item.Has(k)) item.Missing(k, "every network member has " + JoinNames(required));
    NetworkMember<double> m;
    m.name = claim(item, "member");
    m.node_a = node_index(item, "from");
    m.node_b = node_index(item, "to");
    m.section = section_of(item);
    m.offset_a =
        item.Has("offset_from") ? Vector(source, item, "offset_from") : Eigen::Vector3d::Zero();
    m.offset_b =
        item.Has("offset_to") ? Vector(source, item, "offset_to") : Eigen::Vector3d::Zero();
    m.ref = ref_of(item, net.nodes[m.node_b].x + m.offset_b - net.nodes[m.node_a].x - m.offset_a);
    net.members.push_back(m);
  }
  if (top.Has("bodies")) {
    const Where list = top.ValueWhere("bodies");
    const std::vector<YAML::Node> items = ListOf(source, top, "bodies", "bodies");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "bodies"),
                         "a body (a mapping)");
      item.CheckKeys({"name", "at", "m", "Jxx", "Jyy", "Jzz", "Jxy", "Jxz", "Jyz", "c"},
                     "for a network body");
      for (const char* k : {"name", "at", "m"})
        if (!item.Has(k)) item.Missing(k, "every body has name, at and m");
      NetworkBody<double> b;
      b.name = claim(item, "body");
      b.node = node_index(item, "at");
      b.m = item.Number("m");
      b.Jxx = Optional(item, "Jxx", 0.0), b.Jyy = Optional(item, "Jyy", 0.0);
      b.Jzz = Optional(item, "Jzz", 0.0), b.Jxy = Optional(item, "Jxy", 0.0);
      b.Jxz = Optional(item, "Jxz", 0.0), b.Jyz = Optional(item, "Jyz", 0.0);
      b.c = item.Has("c") ? Vector(source, item, "c") : Eigen::Vector3d::Zero();
      net.bodies.push_back(b);
    }
  }
  if (top.Has("springs")) {
    const Where list = top.ValueWhere("springs");
    const std::vector<YAML::Node> items = ListOf(source, top, "springs", "springs");
    const char* keys[] = {"kx", "ky", "kz", "krx", "kry", "krz"};
    const char* dashpots[] = {"cx", "cy", "cz", "crx", "cry", "crz"};
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "springs"),
                         "a spring (a mapping)");
      item.CheckKeys({"name", "at", "kx", "ky", "kz", "krx", "kry", "krz", "cx", "cy", "cz", "crx",
                      "cry", "crz"},
                     "for a spring (stiffnesses k.., dashpots c..)");
      for (const char* k : {"name", "at"})
        if (!item.Has(k)) item.Missing(k, "every spring has name and at");
      NetworkSpring<double> s;
      s.name = claim(item, "spring");
      s.node = node_index(item, "at");
      for (int k = 0; k < 6; ++k) s.k(k) = Optional(item, keys[k], 0.0);
      for (int k = 0; k < 6; ++k) s.c(k) = Optional(item, dashpots[k], 0.0);
      net.springs.push_back(s);
    }
  }
  if (top.Has("dampers")) {
    const Where list = top.ValueWhere("dampers");
    const std::vector<YAML::Node> items = ListOf(source, top, "dampers", "dampers");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "dampers"),
                         "a damper (a mapping with name, from, to and c)");
      item.CheckKeys({"name", "from", "to", "c"}, "for a damper (a dashpot between two nodes)");
      for (const char* k : {"name", "from", "to", "c"})
        if (!item.Has(k)) item.Missing(k, "every damper has name, from, to and c");
      NetworkDamper<double> d;
      d.name = claim(item, "damper");
      d.node_a = node_index(item, "from");
      d.node_b = node_index(item, "to");
      d.c = item.Number("c");
      net.dampers.push_back(d);
    }
  }
  if (top.Has("actuators")) {
    const Where list = top.ValueWhere("actuators");
    const std::vector<YAML::Node> items = ListOf(source, top, "actuators", "actuators");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "actuators"),
                         "an actuator (a mapping with name, at and force or torque)");
      item.CheckKeys({"name", "at", "force", "torque"}, "for an actuator");
      for (const char* k : {"name", "at"})
        if (!item.Has(k)) item.Missing(k, "every actuator has name, at and force or torque");
      if (item.Has("force") == item.Has("torque"))
        source.Fail(item.where(),
                    "expected exactly one of 'force' or 'torque' (its direction [x, y, z], "
                    "global axes) for an actuator");
      NetworkActuator a;
      a.name = claim(item, "actuator");
      a.node = node_index(item, "at");
      a.torque = item.Has("torque");
      a.direction = Vector(source, item, a.torque ? "torque" : "force");
      net.actuators.push_back(a);
    }
  }
  if (top.Has("sensors")) {
    const Where list = top.ValueWhere("sensors");
    const std::vector<YAML::Node> items = ListOf(source, top, "sensors", "sensors");
    const char* const kinds[] = {"displacement", "velocity",         "acceleration",
                                 "rotation",     "angular_velocity", "angular_acceleration"};
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "sensors"),
                         "a sensor (a mapping with name, at, measures and direction)");
      item.CheckKeys({"name", "at", "measures", "direction"}, "for a sensor");
      for (const char* k : {"name", "at", "measures", "direction"})
        if (!item.Has(k)) item.Missing(k, "every sensor has name, at, measures and direction");
      NetworkSensor s;
      s.name = claim(item, "sensor");
      s.node = node_index(item, "at");
      const std::string kind = item.String("measures", "what the sensor measures");
      const auto* it = std::find(std::begin(kinds), std::end(kinds), kind);
      if (it == std::end(kinds))
        source.Fail(item.ValueWhere("measures"),
                    "expected one of displacement, velocity, acceleration, rotation, "
                    "angular_velocity, angular_acceleration, got '" +
                        kind + "'");
      const int k = static_cast<int>(it - std::begin(kinds));
      s.rotation = k >= 3, s.derivative = k % 3;
      s.direction = Vector(source, item, "direction");
      net.sensors.push_back(s);
    }
  }
  if (top.Has("controllers")) {
    const Where list = top.ValueWhere("controllers");
    const std::vector<YAML::Node> items = ListOf(source, top, "controllers", "controllers");
    // An actuator's or sensor's index by its name at key.
    const auto index_of = [&](const MapView& item, const char* key, const auto& list_of) {
      const std::string name = item.Name(key, std::string("an ") + key + " name");
      std::vector<std::string> names;
      for (size_t j = 0; j < list_of.size(); ++j) {
        if (list_of[j].name == name) return static_cast<int>(j);
        names.push_back(list_of[j].name);
      }
      source.Fail(item.ValueWhere(key),
                  std::string("expected one of the ") + key + "s " +
                      (names.empty() ? std::string("(none given)") : JoinNames(names)) + ", got '" +
                      name + "'");
      return -1;
    };
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "controllers"),
                         "a controller (a mapping with name, actuator, sensor and gain)");
      item.CheckKeys({"name", "actuator", "sensor", "gain", "delay"},
                     "for a controller (static output feedback u = -gain y, after an optional "
                     "delay)");
      for (const char* k : {"name", "actuator", "sensor", "gain"})
        if (!item.Has(k)) item.Missing(k, "every controller has name, actuator, sensor and gain");
      NetworkController<double> c;
      c.name = claim(item, "controller");
      c.actuator = index_of(item, "actuator", net.actuators);
      c.sensor = index_of(item, "sensor", net.sensors);
      c.gain = item.Number("gain");
      c.tau = item.Has("delay") ? item.Number("delay") : 0.0;
      net.controllers.push_back(c);
    }
  }
  if (top.Has("tails")) {
    const Where list = top.ValueWhere("tails");
    const std::vector<YAML::Node> items = ListOf(source, top, "tails", "tails");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "tails"),
                         "a tail (a mapping)");
      std::vector<std::string> allowed = {"name", "at", "direction", "ref", "offset"};
      allowed.insert(allowed.end(), section.begin(), section.end());
      for (const char* k : {"kx", "ky", "kz", "krz"}) allowed.push_back(k);
      item.CheckKeys(allowed, "for a tail (an Euler-Bernoulli member on Winkler foundations)");
      std::vector<std::string> needed = {"name", "at", "direction"};
      if (!plane) needed.insert(needed.end(), section.begin(), section.end());
      for (const std::string& k : needed)
        if (!item.Has(k)) item.Missing(k, "every tail has " + JoinNames(needed));
      NetworkTail<double> t;
      t.name = claim(item, "tail");
      t.node = node_index(item, "at");
      t.direction = Vector(source, item, "direction");
      t.section = section_of(item);  // CheckKeys allowed the tail's keys only
      t.offset = item.Has("offset") ? Vector(source, item, "offset") : Eigen::Vector3d::Zero();
      t.ref = ref_of(item, t.direction);
      net.tails.push_back(t);
    }
  }
  if (top.Has("supports")) {
    const Where list = top.ValueWhere("supports");
    const std::vector<YAML::Node> items = ListOf(source, top, "supports", "supports");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "supports"),
                         "a support (a mapping with at and type or fix)");
      item.CheckKeys({"at", "type", "fix"}, "for a network support");
      if (!item.Has("at")) item.Missing("at", "the node supported");
      if (item.Has("type") == item.Has("fix"))
        source.Fail(item.where(),
                    "expected exactly one of 'type' (clamped | pinned | free) or "
                    "'fix' (a list of ux, uy, uz, rx, ry, rz)");
      NetworkSupport s;
      s.node = node_index(item, "at");
      if (item.Has("type")) {
        const std::string type = item.String("type", "clamped, pinned or free");
        if (type == "clamped") {
          s.fixed.fill(true);
        } else if (type == "pinned") {
          s.fixed = {true, true, true, false, false, false};
        } else if (type != "free") {
          source.Fail(item.ValueWhere("type"),
                      "expected clamped, pinned or free, got '" + type + "'");
        }
      } else {
        s.fixed = dof_list(item, "fix");
      }
      for (const auto& other : net.supports)
        if (other.node == s.node)
          source.Fail(item.ValueWhere("at"),
                      "expected at most one support per node, got a "
                      "second one at '" +
                          net.nodes[s.node].name + "'");
      net.supports.push_back(s);
    }
  }
  try {
    net.Validate();
  } catch (const std::invalid_argument& e) {
    // Point at the item the message names ("member 'beam1': ...").
    const std::string what = e.what();
    Where where = top.where();
    const size_t q1 = what.find('\''), q2 = q1 == std::string::npos ? q1 : what.find('\'', q1 + 1);
    if (q2 != std::string::npos) {
      const auto it = where_of.find(what.substr(q1 + 1, q2 - q1 - 1));
      if (it != where_of.end()) where = it->second;
    }
    source.Fail(where, what);
  }
  return net;
}

}  // namespace

Network<double> ParseNetwork(const std::string& yaml_text, const std::string& source_name) {
  const Source source(source_name);
  const YAML::Node doc = LoadYaml(source, yaml_text);
  if (!doc.IsMap())
    source.Fail(YAML::Mark(), "", "expected a mapping of model keys, got " + Describe(doc));
  return BuildNetwork(source, doc, source_name);
}

Network<double> LoadNetworkFile(const std::string& path) {
  return ParseNetwork(ReadModelText(path), path);
}

}  // namespace holzer
