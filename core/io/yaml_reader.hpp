// Internal to holzer::io: reading YAML mappings and lists with errors that name the file, line,
// column and key path (shared by the planar and the network model files). Not installed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "core/io/model_file.hpp"

namespace holzer::io_detail {

/// A position in the file and the key path it belongs to.
struct Where {
  YAML::Mark mark = YAML::Mark::null_mark();
  std::string key;
};

/// The file being read: names it in every error.
class Source {
 public:
  explicit Source(std::string name) : name_(std::move(name)) {}

  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& detail) const {
    // yaml-cpp counts lines and columns from 0; a null mark (-1) means "no position".
    throw ModelFileError(name_, mark.line >= 0 ? mark.line + 1 : 0,
                         mark.column >= 0 ? mark.column + 1 : 0, key, detail);
  }
  [[noreturn]] void Fail(const Where& where, const std::string& detail) const {
    Fail(where.mark, where.key, detail);
  }

 private:
  std::string name_;
};

inline int Line(const YAML::Mark& mark) { return mark.line + 1; }

/// "a list", "a mapping", "nothing" or the quoted scalar, for "got ..." in messages.
inline std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
      return "nothing (an empty value)";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

inline std::string JoinNames(const std::vector<std::string>& names, size_t limit = 20) {
  std::string out;
  for (size_t i = 0; i < names.size() && i < limit; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > limit) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}

/// Levenshtein distance, for "did you mean" hints on unknown keys.
inline size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// A YAML mapping with its key path. Keys must be scalars and appear once.
class MapView {
 public:
  MapView(const Source& source, const YAML::Node& node, const Where& where, const std::string& what)
      : source_(source), where_(where) {
    if (!node.IsMap()) source.Fail(where, "expected " + what + ", got " + Describe(node));
    if (node.Mark().line >= 0) where_.mark = node.Mark();
    for (YAML::const_iterator it = node.begin(); it != node.end(); ++it) {
      const YAML::Node key = it->first;  // a copy: it-> returns a temporary proxy
      if (!key.IsScalar()) {
        source.Fail(key.Mark(), where.key,
                    "expected keys that are plain words, got " + Describe(key) + " as a key");
      }
      for (const Entry& e : entries_) {
        if (e.name == key.Scalar()) {
          source.Fail(key.Mark(), Path(key.Scalar()),
                      "expected each key once, got '" + key.Scalar() +
                          "' again (first given at line " + std::to_string(Line(e.key.Mark())) +
                          ")");
        }
      }
      entries_.push_back({key.Scalar(), key, it->second});
    }
  }

  /// Rejects keys outside allowed, naming the allowed ones (and the closest, if close).
  void CheckKeys(const std::vector<std::string>& allowed, const std::string& context) const {
    for (const Entry& e : entries_) {
      if (std::find(allowed.begin(), allowed.end(), e.name) != allowed.end()) continue;
      std::string hint;
      size_t best = 3;
      for (const std::string& a : allowed) {
        const size_t d = EditDistance(e.name, a);
        if (d < best && 2 * d <= a.size()) {  // close, and not just short
          best = d;
          hint = " (did you mean '" + a + "'?)";
        }
      }
      source_.Fail(e.key.Mark(), Path(e.name),
                   "expected one of the keys " + JoinNames(allowed, allowed.size()) + " " +
                       context + ", got unknown key '" + e.name + "'" + hint);
    }
  }

  bool Has(const std::string& key) const { return Find(key) != nullptr; }
  YAML::Node Get(const std::string& key) const { return Require(key).value; }
  std::string Path(const std::string& key) const {
    return where_.key.empty() ? key : where_.key + "." + key;
  }
  /// Where the value of key is (its key's position when the value is empty).
  Where ValueWhere(const std::string& key) const {
    const Entry& e = Require(key);
    const bool has_mark = !e.value.IsNull() && e.value.Mark().line >= 0;
    return {has_mark ? e.value.Mark() : e.key.Mark(), Path(key)};
  }
  const Where& where() const { return where_; }

  /// A non-empty scalar string.
  std::string String(const std::string& key, const std::string& what) const {
    const YAML::Node value = Get(key);
    if (!value.IsScalar() || value.Scalar().empty())
      source_.Fail(ValueWhere(key), "expected " + what + ", got " + Describe(value));
    return value.Scalar();
  }

  /// A name usable in NAME.PROPERTY: letters, digits, '_' and '-'.
  std::string Name(const std::string& key, const std::string& what) const {
    const std::string name = String(key, what);
    for (char c : name) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
        source_.Fail(ValueWhere(key), "expected " + what +
                                          " made of letters, digits, '_' and '-', got '" + name +
                                          "' (character '" + std::string(1, c) + "')");
      }
    }
    return name;
  }

  /// A number or an arithmetic expression.
  double Number(const std::string& key) const {
    const YAML::Node value = Get(key);
    if (!value.IsScalar())
      source_.Fail(ValueWhere(key), "expected a number, got " + Describe(value));
    try {
      return EvaluateArithmetic(value.Scalar());
    } catch (const std::invalid_argument& e) {
      source_.Fail(ValueWhere(key), e.what());
    }
  }

  /// Fails for a missing required key; why says what needs it (may be empty).
  [[noreturn]] void Missing(const std::string& key, const std::string& why) const {
    source_.Fail(where_.mark, Path(key),
                 "expected the required key '" + key + "'" + (why.empty() ? "" : " (" + why + ")") +
                     ", got " + (entries_.empty() ? "an empty mapping" : "a mapping without it"));
  }

 private:
  struct Entry {
    std::string name;
    YAML::Node key, value;
  };

  const Entry* Find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.name == key) return &e;
    return nullptr;
  }
  const Entry& Require(const std::string& key) const {
    const Entry* e = Find(key);
    if (!e) Missing(key, "");
    return *e;
  }

  const Source& source_;
  Where where_;
  std::vector<Entry> entries_;
};

/// A list under key of map (absent: empty, when optional).
inline std::vector<YAML::Node> ListOf(const Source& source, const MapView& map,
                                      const std::string& key, const std::string& what) {
  const YAML::Node node = map.Get(key);
  if (node.IsNull()) return {};  // "bodies:" with nothing after it: an empty list
  if (!node.IsSequence())
    source.Fail(map.ValueWhere(key), "expected a list of " + what + ", got " + Describe(node));
  std::vector<YAML::Node> items;
  for (YAML::const_iterator it = node.begin(); it != node.end(); ++it) items.push_back(*it);
  return items;
}

/// Where an item of a list is (the list's position when the item is empty).
inline Where ItemWhere(const Where& list, const YAML::Node& item, size_t index,
                       const std::string& key) {
  Where w{list.mark, key + "[" + std::to_string(index) + "]"};
  if (!item.IsNull() && item.Mark().line >= 0) w.mark = item.Mark();
  return w;
}

/// The YAML document of text; a syntax error fails with its position.
inline YAML::Node LoadYaml(const Source& source, const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    source.Fail(e.mark, "", "expected valid YAML, got a syntax error: " + e.msg);
  }
}

/// The top mapping's optional `holzer: 1` and required `kind: KIND`.
inline void CheckVersionAndKind(const Source& source, const MapView& top, const std::string& kind) {
  if (top.Has("holzer") && top.Number("holzer") != 1.0)
    source.Fail(top.ValueWhere("holzer"),
                "expected schema version 1, got " + Describe(top.Get("holzer")));
  if (top.String("kind", "'" + kind + "'") != kind)
    source.Fail(top.ValueWhere("kind"),
                "expected '" + kind + "', got " + Describe(top.Get("kind")));
}

/// A list of three numbers [x, y, z] under key of map.
inline Eigen::Vector3d Vector(const Source& source, const MapView& map, const std::string& key) {
  const YAML::Node node = map.Get(key);
  const Where where = map.ValueWhere(key);
  if (!node.IsSequence() || node.size() != 3)
    source.Fail(where, "expected a list of three numbers [x, y, z], got " + Describe(node));
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const YAML::Node item = node[i];
    if (!item.IsScalar()) source.Fail(where, "expected a number, got " + Describe(item));
    try {
      v(i) = EvaluateArithmetic(item.Scalar());
    } catch (const std::invalid_argument& e) {
      source.Fail(where, e.what());
    }
  }
  return v;
}

}  // namespace holzer::io_detail
