#include "core/io/model_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "core/io/yaml_reader.hpp"

namespace holzer {

namespace {

std::string FormatError(const std::string& source, int line, int column, const std::string& key,
                        const std::string& detail) {
  std::string text = source;
  if (line > 0) {
    text += ":" + std::to_string(line);
    if (column > 0) text += ":" + std::to_string(column);
  }
  text += ": ";
  if (!key.empty()) text += key + ": ";
  return text + detail;
}

}  // namespace

ModelFileError::ModelFileError(const std::string& source, int line, int column,
                               const std::string& key, const std::string& detail)
    : std::invalid_argument(FormatError(source, line, column, key, detail)),
      source_(source),
      line_(line),
      column_(column),
      key_(key),
      detail_(detail) {}

// ---------------------------------------------------------------------------------------------
// Arithmetic: a recursive-descent parser of
//   sum     = product { ("+" | "-") product }
//   product = unary { ("*" | "/") unary }
//   unary   = ("+" | "-") unary | power
//   power   = primary [ "^" unary ]            (right-associative: 2^3^2 = 2^9)
//   primary = number | "(" sum ")"
//   number  = digits [ "." [digits] ] [ exponent ] | "." digits [ exponent ]
//   exponent = ("e" | "E") [ "+" | "-" ] digits
// with blanks allowed between tokens.
// ---------------------------------------------------------------------------------------------
namespace {

class ArithmeticParser {
 public:
  explicit ArithmeticParser(const std::string& text) : text_(text) {}

  double Parse() {
    SkipBlanks();
    if (AtEnd()) {
      throw std::invalid_argument("expected a number or an arithmetic expression, got " +
                                  std::string(text_.empty() ? "an empty string" : "only blanks"));
    }
    const double value = Sum();
    SkipBlanks();
    if (!AtEnd()) Fail("an operator (+ - * / ^) or the end");
    if (!std::isfinite(value)) {
      std::ostringstream os;
      os << "expected a finite value, got " << value << " from '" << text_ << "'";
      throw std::invalid_argument(os.str());
    }
    return value;
  }

 private:
  static constexpr int kMaxDepth = 200;

  bool AtEnd() const { return pos_ >= text_.size(); }
  char Peek() const { return AtEnd() ? '\0' : text_[pos_]; }
  void SkipBlanks() {
    while (!AtEnd() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool Accept(char c) {
    SkipBlanks();
    if (Peek() != c) return false;
    ++pos_;
    return true;
  }

  [[noreturn]] void Fail(const std::string& expected) const {
    const std::string got = AtEnd() ? "the end" : "'" + text_.substr(pos_, 1) + "'";
    throw std::invalid_argument("expected " + expected + " at character " +
                                std::to_string(pos_ + 1) + " of '" + text_ + "', got " + got);
  }

  struct DepthGuard {
    explicit DepthGuard(ArithmeticParser& p) : parser(p) {
      if (++parser.depth_ > kMaxDepth) parser.Fail("at most 200 nested operations");
    }
    ~DepthGuard() { --parser.depth_; }
    ArithmeticParser& parser;
  };

  double Sum() {
    double value = Product();
    for (;;) {
      if (Accept('+')) {
        value += Product();
      } else if (Accept('-')) {
        value -= Product();
      } else {
        return value;
      }
    }
  }

  double Product() {
    double value = Unary();
    for (;;) {
      if (Accept('*')) {
        value *= Unary();
      } else if (Accept('/')) {
        value /= Unary();
      } else {
        return value;
      }
    }
  }

  double Unary() {
    const DepthGuard guard(*this);
    if (Accept('+')) return Unary();
    if (Accept('-')) return -Unary();
    return Power();
  }

  double Power() {
    const double base = Primary();
    if (Accept('^')) {
      const double exponent = Unary();
      return std::pow(base, exponent);
    }
    return base;
  }

  double Primary() {
    const DepthGuard guard(*this);
    if (Accept('(')) {
      const double value = Sum();
      if (!Accept(')')) Fail("')'");
      return value;
    }
    return Number();
  }

  double Number() {
    SkipBlanks();
    const size_t start = pos_;
    auto digits = [&] {
      const size_t from = pos_;
      while (!AtEnd() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      return pos_ - from;
    };
    size_t mantissa_digits = digits();
    if (Peek() == '.') {
      ++pos_;
      mantissa_digits += digits();
    }
    if (mantissa_digits == 0) {
      pos_ = start;
      Fail("a number or '('");
    }
    if (Peek() == 'e' || Peek() == 'E') {
      ++pos_;
      if (Peek() == '+' || Peek() == '-') ++pos_;
      if (digits() == 0) Fail("the digits of an exponent");
    }
    double value = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const std::from_chars_result r = std::from_chars(first, last, value);
    if (r.ec != std::errc() || r.ptr != last) {
      throw std::invalid_argument("expected a finite number, got '" + std::string(first, last) +
                                  "' (out of the range of double) in '" + text_ + "'");
    }
    return value;
  }

  const std::string& text_;
  size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

double EvaluateArithmetic(const std::string& text) { return ArithmeticParser(text).Parse(); }

std::vector<std::pair<std::string, std::string>> SplitUnits(const std::string& units) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t begin = 0;
  while (begin < units.size()) {
    size_t end = units.find(", ", begin);
    if (end == std::string::npos) end = units.size();
    const std::string entry = units.substr(begin, end - begin);
    const size_t colon = entry.find(": ");
    if (colon == std::string::npos) {
      out.emplace_back("", entry);
    } else {
      out.emplace_back(entry.substr(0, colon), entry.substr(colon + 2));
    }
    begin = end + 2;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// YAML -> Model<double>
// ---------------------------------------------------------------------------------------------
namespace {

constexpr int kSchemaVersion = 1;

using namespace io_detail;  // NOLINT: the shared YAML reading helpers

/// Positions of one member, body or support and of its numeric keys, to map Validate()'s
/// verdict back to a line.
struct ItemRecord {
  Where where;
  std::string name;
  std::vector<std::pair<std::string, Where>> properties;  // property -> where its value is
};

/// Member types: name, required and optional numeric properties, a description for messages.
struct MemberType {
  const char* name;
  std::vector<std::string> properties;
  std::vector<std::string> optional_properties;
  const char* description;
};

const std::vector<MemberType>& MemberTypes() {
  static const std::vector<MemberType> types = {
      {"euler_bernoulli",
       {"L", "EI", "m"},
       {"k", "F0", "G"},
       "planar Euler-Bernoulli bending, optionally on a Winkler foundation k, with an axial "
       "preload F0 (tension > 0) and a Pasternak shear layer G"},
  };
  return types;
}

bool ContainsToken(const std::string& text, const std::string& token) {
  auto is_name_char = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  };
  for (size_t pos = text.find(token); pos != std::string::npos; pos = text.find(token, pos + 1)) {
    const bool starts = pos == 0 || !is_name_char(text[pos - 1]);
    const size_t end = pos + token.size();
    const bool ends = end == text.size() || !is_name_char(text[end]) ||
                      (text[end] == '.' && (end + 1 == text.size() || text[end + 1] == ' '));
    if (starts && ends) return true;
  }
  return false;
}

/// Runs Model::Validate() and, if it throws, points at the member, body or support whose
/// addition makes it fail (models grown item by item) and at the property the message names.
void ValidateAt(const Source& source, const Model<double>& model, const Where& top,
                const std::vector<ItemRecord>& members, const std::vector<ItemRecord>& bodies,
                const std::vector<ItemRecord>& supports, const std::vector<ItemRecord>& tails) {
  std::string message;
  try {
    model.Validate();
    return;
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  auto fails = [](const Model<double>& m) {
    try {
      m.Validate();
      return false;
    } catch (const std::invalid_argument&) {
      return true;
    }
  };
  Model<double> partial;
  partial.nodes = model.nodes;
  const ItemRecord* culprit = nullptr;
  for (size_t i = 0; i < model.members.size() && !culprit; ++i) {
    partial.members.push_back(model.members[i]);
    if (fails(partial)) culprit = &members[i];
  }
  for (size_t i = 0; i < model.bodies.size() && !culprit; ++i) {
    partial.bodies.push_back(model.bodies[i]);
    if (fails(partial)) culprit = &bodies[i];
  }
  for (size_t i = 0; i < model.supports.size() && !culprit; ++i) {
    partial.supports.push_back(model.supports[i]);
    if (fails(partial)) culprit = &supports[i];
  }
  for (size_t i = 0; i < model.tails.size() && !culprit; ++i) {
    partial.tails.push_back(model.tails[i]);
    if (fails(partial)) culprit = &tails[i];
  }
  Where where = top;
  if (culprit) {
    where = culprit->where;
    for (const auto& [property, property_where] : culprit->properties) {
      const std::string parameter = culprit->name + "." + property;
      if (ContainsToken(message, parameter)) {
        where = property_where;
        // Validate() prints 6 decimals ("got -0.000000" for -1e-9): give the value in full.
        char value[32];
        const std::to_chars_result r =
            std::to_chars(value, value + sizeof value, model.Parameter(parameter));
        message += " (the file gives " + std::string(value, r.ptr) + ")";
        break;
      }
    }
  }
  source.Fail(where, message);
}

/// The nodes: declared under `nodes:` or created by first mention in the members.
class NodeTable {
 public:
  NodeTable(const Source& source, Model<double>& model) : source_(source), model_(model) {}

  void Declare(const std::string& name, const Where& where) {
    if (model_.FindNode(name) >= 0) {
      source_.Fail(where, "expected each node once, got '" + name + "' again (first at line " +
                              std::to_string(Line(declared_at_[name].mark)) + ")");
    }
    model_.AddNode(name);
    declared_at_[name] = where;
    declared_ = true;
  }

  /// Node index of a member end.
  int MemberEnd(const std::string& name, const Where& where) {
    if (declared_ && model_.FindNode(name) < 0) {
      source_.Fail(where, "expected a node listed under nodes (" + JoinNames(model_.nodes) +
                              "), got '" + name + "'");
    }
    const int node = model_.AddNode(name);
    touched_.insert(node);
    return node;
  }

  /// Node index of a body or support: a node some member touches.
  int Attachment(const std::string& name, const Where& where) const {
    const int node = model_.FindNode(name);
    if (node < 0 || touched_.count(node) == 0) {
      std::vector<std::string> candidates;
      for (int i : touched_) candidates.push_back(model_.nodes[i]);
      source_.Fail(where, "expected a node that a member touches (" + JoinNames(candidates) +
                              "), got '" + name + "'");
    }
    return node;
  }

  /// Every declared node must be touched by a member.
  void CheckAllTouched() const {
    for (size_t i = 0; i < model_.nodes.size(); ++i) {
      if (touched_.count(static_cast<int>(i)) == 0) {
        const auto it = declared_at_.find(model_.nodes[i]);
        source_.Fail(it->second, "expected every listed node to be an end of a member, got '" +
                                     model_.nodes[i] + "' that no member touches");
      }
    }
  }

 private:
  const Source& source_;
  Model<double>& model_;
  bool declared_ = false;
  std::map<std::string, Where> declared_at_;
  std::set<int> touched_;
};

std::string FileStem(const std::string& source_name) {
  const std::string stem = std::filesystem::path(source_name).stem().string();
  return stem.empty() ? "model" : stem;
}

Model<double> BuildModel(const Source& source, const YAML::Node& root,
                         const std::string& source_name) {
  const MapView top(source, root, {YAML::Mark(), ""},
                    "a mapping at the top level (holzer, name, units, nodes, members, bodies, "
                    "supports, tails)");
  top.CheckKeys({"holzer", "name", "units", "nodes", "members", "bodies", "supports", "tails"},
                "at the top level");
  Model<double> model;

  if (top.Has("holzer")) {
    const YAML::Node v = top.Get("holzer");
    if (!v.IsScalar() || v.Scalar() != std::to_string(kSchemaVersion)) {
      source.Fail(
          top.ValueWhere("holzer"),
          "expected schema version " + std::to_string(kSchemaVersion) + ", got " + Describe(v));
    }
  }

  model.name = top.Has("name") ? top.String("name", "a model name") : FileStem(source_name);

  if (top.Has("units")) {
    const MapView units(source, top.Get("units"), top.ValueWhere("units"),
                        "a mapping such as {length: m, mass: kg, time: s, force: N}");
    const std::vector<std::string> quantities = {"length", "mass", "time", "force"};
    units.CheckKeys(quantities, "under units");
    for (const std::string& q : quantities) {
      if (!units.Has(q)) continue;
      const std::string unit = units.String(q, "a unit name such as m, kg, s, N, ft, slug, lbf");
      if (unit.find_first_of(",:") != std::string::npos) {
        source.Fail(units.ValueWhere(q),
                    "expected a unit name without ',' or ':', got '" + unit + "'");
      }
      model.units += (model.units.empty() ? "" : ", ") + q + ": " + unit;
    }
  }

  NodeTable nodes(source, model);
  if (top.Has("nodes")) {
    const Where list = top.ValueWhere("nodes");
    const std::vector<YAML::Node> items = ListOf(source, top, "nodes", "nodes ({name: ...})");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView node(source, items[i], ItemWhere(list, items[i], i, "nodes"),
                         "a node entry such as {name: root}");
      node.CheckKeys({"name"}, "for a node (coordinates x, y, z are not supported yet)");
      if (!node.Has("name")) node.Missing("name", "the node's name");
      nodes.Declare(node.Name("name", "a node name"), node.ValueWhere("name"));
    }
  }

  std::map<std::string, Where> names;  // member and body names -> where first given
  auto claim_name = [&](const MapView& item, const std::string& what) {
    const std::string name = item.Name("name", "a " + what + " name");
    const auto it = names.find(name);
    if (it != names.end()) {
      source.Fail(item.ValueWhere("name"),
                  "expected a name unique among members and bodies, got '" + name +
                      "', already used at line " + std::to_string(Line(it->second.mark)));
    }
    names[name] = item.ValueWhere("name");
    return name;
  };

  if (!top.Has("members")) top.Missing("members", "a non-empty list of members");
  std::vector<ItemRecord> member_records;
  {
    const Where list = top.ValueWhere("members");
    const std::vector<YAML::Node> items = ListOf(source, top, "members", "members");
    if (items.empty()) {
      source.Fail(list, "expected a non-empty list of members, got " +
                            Describe(top.Get("members")) + " without entries");
    }
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "members"),
                         "a member (a mapping with name, from, to, L, EI, m)");
      const MemberType* type = &MemberTypes().front();
      if (item.Has("type")) {
        const std::string type_name = item.String("type", "a member type");
        const auto it = std::find_if(MemberTypes().begin(), MemberTypes().end(),
                                     [&](const MemberType& t) { return type_name == t.name; });
        if (it == MemberTypes().end()) {
          std::vector<std::string> known;
          for (const MemberType& t : MemberTypes()) known.push_back(t.name);
          source.Fail(item.ValueWhere("type"),
                      "expected a member type (" + JoinNames(known) + "), got '" + type_name + "'");
        }
        type = &*it;
      }
      std::vector<std::string> keys = {"name", "type", "from", "to"};
      keys.insert(keys.end(), type->properties.begin(), type->properties.end());
      std::vector<std::string> allowed = keys;
      allowed.insert(allowed.end(), type->optional_properties.begin(),
                     type->optional_properties.end());
      item.CheckKeys(allowed, "for a member of type " + std::string(type->name) + " (" +
                                  type->description + ")");
      for (const std::string& k : keys) {
        if (k != "type" && !item.Has(k)) {
          std::vector<std::string> required = keys;
          required.erase(std::find(required.begin(), required.end(), "type"));
          item.Missing(
              k, "a member of type " + std::string(type->name) + " has " + JoinNames(required));
        }
      }
      Member<double> member;
      member.name = claim_name(item, "member");
      member.node_a = nodes.MemberEnd(item.Name("from", "a node name"), item.ValueWhere("from"));
      member.node_b = nodes.MemberEnd(item.Name("to", "a node name"), item.ValueWhere("to"));
      if (member.node_a == member.node_b) {
        source.Fail(item.ValueWhere("to"), "expected a node other than from ('" +
                                               model.nodes[member.node_a] + "'), got '" +
                                               model.nodes[member.node_b] + "'");
      }
      member.beam.L = item.Number("L");
      member.beam.EI = item.Number("EI");
      member.beam.m = item.Number("m");
      member.beam.k = item.Has("k") ? item.Number("k") : 0.0;
      member.beam.F0 = item.Has("F0") ? item.Number("F0") : 0.0;
      member.beam.G = item.Has("G") ? item.Number("G") : 0.0;
      ItemRecord record{item.where(), member.name, {}};
      for (const std::string& p : type->properties)
        record.properties.emplace_back(p, item.ValueWhere(p));
      for (const std::string& p : type->optional_properties)
        if (item.Has(p)) record.properties.emplace_back(p, item.ValueWhere(p));
      member_records.push_back(record);
      model.members.push_back(member);
    }
  }
  nodes.CheckAllTouched();

  std::vector<ItemRecord> body_records;
  if (top.Has("bodies")) {
    const Where list = top.ValueWhere("bodies");
    const std::vector<YAML::Node> items = ListOf(source, top, "bodies", "bodies");
    std::map<int, Where> body_at;
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "bodies"),
                         "a body (a mapping with name, at, m and optionally J, rL, rR, kw, kt)");
      item.CheckKeys({"name", "at", "m", "J", "rL", "rR", "kw", "kt"}, "for a rigid body");
      for (const char* k : {"name", "at", "m"})
        if (!item.Has(k)) item.Missing(k, "every body has name, at, m");
      Body<double> body;
      body.name = claim_name(item, "body");
      const std::string at = item.Name("at", "a node name");
      body.node = nodes.Attachment(at, item.ValueWhere("at"));
      const auto first = body_at.find(body.node);
      if (first != body_at.end()) {
        source.Fail(item.ValueWhere("at"),
                    "expected at most one body per node, got a second body at node '" + at +
                        "' (the first is at line " + std::to_string(Line(first->second.mark)) +
                        ")");
      }
      body_at[body.node] = item.ValueWhere("at");
      ItemRecord record{item.where(), body.name, {}};
      auto optional = [&](const std::string& key, double fallback) {
        if (!item.Has(key)) return fallback;
        record.properties.emplace_back(key, item.ValueWhere(key));
        return item.Number(key);
      };
      body.body.m = optional("m", 0.0);
      body.body.J = optional("J", 0.0);
      body.body.kw = optional("kw", 0.0);
      body.body.kt = optional("kt", 0.0);
      body.body.rL = optional("rL", 0.0);
      body.body.rR = optional("rR", 0.0);
      body_records.push_back(record);
      model.bodies.push_back(body);
    }
  }

  std::vector<ItemRecord> support_records;
  if (top.Has("supports")) {
    const Where list = top.ValueWhere("supports");
    const std::vector<YAML::Node> items = ListOf(source, top, "supports", "supports");
    std::map<int, Where> support_at;
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "supports"),
                         "a support (a mapping with at, type)");
      item.CheckKeys({"at", "type"}, "for a support");
      for (const char* k : {"at", "type"})
        if (!item.Has(k)) item.Missing(k, "every support has at and type");
      Support support;
      const std::string at = item.Name("at", "a node name");
      support.node = nodes.Attachment(at, item.ValueWhere("at"));
      const auto first = support_at.find(support.node);
      if (first != support_at.end()) {
        source.Fail(item.ValueWhere("at"),
                    "expected at most one support per node, got a second support at node '" + at +
                        "' (the first is at line " + std::to_string(Line(first->second.mark)) +
                        ")");
      }
      support_at[support.node] = item.ValueWhere("at");
      const std::string kind = item.String("type", "a support type");
      try {
        support.kind = ParseSupportKind(kind);
      } catch (const std::invalid_argument& e) {
        source.Fail(item.ValueWhere("type"), e.what());
      }
      support_records.push_back({item.where(), "", {}});
      model.supports.push_back(support);
    }
  }

  std::vector<ItemRecord> tail_records;
  if (top.Has("tails")) {
    const Where list = top.ValueWhere("tails");
    const std::vector<YAML::Node> items = ListOf(source, top, "tails", "tails");
    for (size_t i = 0; i < items.size(); ++i) {
      const MapView item(source, items[i], ItemWhere(list, items[i], i, "tails"),
                         "a semi-infinite member (a mapping with name, at, direction, EI, m and "
                         "optionally k)");
      item.CheckKeys({"name", "at", "direction", "EI", "m", "k"},
                     "for a semi-infinite member (tail)");
      for (const char* k : {"name", "at", "direction", "EI", "m"})
        if (!item.Has(k)) item.Missing(k, "every tail has name, at, direction, EI, m");
      Tail<double> tail;
      tail.name = claim_name(item, "tail");
      tail.node = nodes.Attachment(item.Name("at", "a node name"), item.ValueWhere("at"));
      const double direction = item.Number("direction");
      if (direction != 1.0 && direction != -1.0) {
        source.Fail(item.ValueWhere("direction"),
                    "expected +1 (the tail extends to x -> +inf) or -1 (to x -> -inf), got " +
                        item.Get("direction").Scalar());
      }
      tail.direction = direction > 0 ? 1 : -1;
      tail.EI = item.Number("EI");
      tail.m = item.Number("m");
      tail.k = item.Has("k") ? item.Number("k") : 0.0;
      ItemRecord record{item.where(), tail.name, {}};
      for (const char* p : {"EI", "m", "k"})
        if (item.Has(p)) record.properties.emplace_back(p, item.ValueWhere(p));
      tail_records.push_back(record);
      model.tails.push_back(tail);
    }
  }

  ValidateAt(source, model, top.where(), member_records, body_records, support_records,
             tail_records);
  return model;
}

}  // namespace

Model<double> ParseModel(const std::string& yaml_text, const std::string& source_name) {
  const Source source(source_name);
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(yaml_text);
  } catch (const YAML::Exception& e) {
    source.Fail(e.mark, "", "expected valid YAML, got a syntax error: " + e.msg);
  }
  const YAML::Mark start;  // line 1, column 1
  if (documents.empty() || documents[0].IsNull()) {
    source.Fail(start, "",
                "expected a mapping with at least the key 'members', got an empty document");
  }
  if (documents.size() > 1) {
    const YAML::Mark second = documents[1].Mark().line >= 0 ? documents[1].Mark() : start;
    source.Fail(second, "",
                "expected one YAML document, got " + std::to_string(documents.size()) +
                    " (separated by ---)");
  }
  return BuildModel(source, documents[0], source_name);
}

std::string ReadModelText(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw ModelFileError(path, 0, 0, "", "expected a model file, got no file at this path");
  if (std::filesystem::is_directory(status))
    throw ModelFileError(path, 0, 0, "", "expected a model file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ModelFileError(path, 0, 0, "",
                         "expected a readable model file, got one that cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad())
    throw ModelFileError(path, 0, 0, "", "expected a readable model file, got a read error");
  return text.str();
}

Model<double> LoadModelFile(const std::string& path) {
  return ParseModel(ReadModelText(path), path);
}

}  // namespace holzer
