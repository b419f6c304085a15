// Model files: YAML text -> Model<double>, with errors that point at the file, line, column and
// key and say what was expected.
//
// Schema, version 1 (planar models; the README copies this block)
// ----------------------------------------------------------------
//   holzer: 1                 # schema version, optional, must be 1 if given
//   name: cantilever          # optional, default: the file stem ("cantilever" for cantilever.yaml)
//   units: {length: m, mass: kg, time: s, force: N}
//                             # optional but recommended; keys among length, mass, time, force;
//                             # values are free text (no ',' or ':'), reported, never converted
//   nodes:                    # optional: declares the nodes (see "Nodes" below)
//     - name: root
//     - name: tip
//   members:                  # required, non-empty list
//     - name: beam            # required, unique among members and bodies
//       type: euler_bernoulli # optional, default euler_bernoulli (the only type for now)
//       from: root            # required node names; without `nodes:` a node is created by its
//       to: tip               # first mention here; from != to
//       L: 1.0                # required: length (> 0)
//       EI: 1.0               # required: bending stiffness (> 0)
//       m: 1.0                # required: mass per length (>= 0; 0: massless)
//       k: 0.0                # optional, default 0: Winkler foundation modulus (>= 0), force
//                             #   per length per unit deflection
//   bodies:                   # optional list of rigid bodies, at most one per node
//     - name: tip             # required, unique among members and bodies
//       at: tip               # required: a node that some member touches
//       m: 1.0                # required: mass (>= 0)
//       J: 0.0                # optional, default 0: rotary inertia about the c.g. (>= 0)
//       rL: 0.0               # optional, default 0: the c.g. lies rL after the end of the member
//                             #   arriving at the node (the member whose `to` is this node)
//       rR: 0.0               # optional, default 0: the member leaving the node (whose `from`
//                             #   is this node) starts rR after the c.g.
//       kw: 0.0               # optional, default 0: grounding spring on w_cg (a sleeper, a
//       kt: 0.0               #   mount; m: 0 makes a pure spring) and on the rotation
//   supports:                 # optional list, at most one per node; unsupported nodes are free
//     - at: root              # required: a node that some member touches
//       type: clamped         # required: clamped | pinned | sliding | free
//   tails:                    # optional list of semi-infinite members (core/semi_infinite.hpp)
//     - name: left            # required, unique among members, bodies and tails
//       at: root              # required: a node that some member touches
//       direction: -1         # required: +1 extends to x -> +inf, -1 to x -> -inf; at most
//                             #   one tail per direction at a node
//       EI: 1.0               # required (> 0)
//       m: 1.0                # required (> 0)
//       k: 0.0                # optional, default 0: Winkler modulus (>= 0)
//
// Names (members, bodies, nodes): letters, digits, '_' and '-' (no '.', ',', '=', '#', spaces),
// so that NAME.PROPERTY (e.g. beam.EI, tip.m) addresses every numeric property unambiguously on
// the command line (--set beam.EI=2, --wrt beam.EI,tip.m).
//
// Numbers: every numeric value is a YAML number or a string holding arithmetic of decimal
// numbers with + - * / ^ and parentheses, e.g. "66.24*10/18" or 3.391*0.5^2. Precedence:
// ^ (right-associative) above unary +/- above * / above binary + -, so -2^2 = -4 and
// 2^-1 = 0.5. No variables, no functions; the result must be finite.
//
// Nodes: without `nodes:` the nodes are the distinct `from`/`to` names in order of first
// mention. With `nodes:` (a list of maps whose only key for now is `name`) the nodes are those,
// in that order; every `from`/`to` must name a listed node and every listed node must be touched
// by a member. The 3-D schema will add node coordinates (x, y, z) to these entries, and member
// types with more properties (EIx, EIy, GJ, EA, ...) to `members`; version-1 files stay valid.
//
// Every key is checked: an unknown key (a typo such as EIx in a planar member), a key given
// twice, a missing required key, a value of the wrong kind, a duplicate name, a body or support
// at a node no member touches, a second body or support at a node, a value that
// Model::Validate() rejects and YAML syntax errors all throw ModelFileError.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"

namespace holzer {

/// Bad model file. what() reads "SOURCE:LINE:COLUMN: KEY: DETAIL" (LINE and COLUMN 1-based;
/// "SOURCE: DETAIL" when no position applies, e.g. a missing file).
class ModelFileError : public std::invalid_argument {
 public:
  ModelFileError(const std::string& source, int line, int column, const std::string& key,
                 const std::string& detail);

  const std::string& source() const { return source_; }
  int line() const { return line_; }               ///< 1-based; 0 when unknown
  int column() const { return column_; }           ///< 1-based; 0 when unknown
  const std::string& key() const { return key_; }  ///< key path, e.g. "members[1].EI"; may be empty
  const std::string& detail() const { return detail_; }  ///< the message without the position

 private:
  std::string source_;
  int line_;
  int column_;
  std::string key_;
  std::string detail_;
};

/// Reads and parses the model file at path (see the schema above); the source name in errors
/// is path. Throws ModelFileError, also when the file is missing or unreadable.
Model<double> LoadModelFile(const std::string& path);

/// The text of a model file (either kind); throws ModelFileError for a missing, unreadable or
/// directory path.
std::string ReadModelText(const std::string& path);

/// Parses a model from YAML text; source_name names it in errors and its stem is the default
/// model name. Throws ModelFileError.
Model<double> ParseModel(const std::string& yaml_text, const std::string& source_name);

/// Value of an arithmetic expression of decimal numbers with + - * / ^ and parentheses (the
/// grammar of numeric values in model files). Throws std::invalid_argument
/// "expected ..., got ..." naming the offending character position; non-finite results are
/// rejected.
double EvaluateArithmetic(const std::string& text);

/// The (quantity, unit) pairs of a Model::units string written by ParseModel, which joins them
/// as "length: m, mass: kg" in file order. An entry without ": " is returned with an empty
/// quantity (units set by hand as free text).
std::vector<std::pair<std::string, std::string>> SplitUnits(const std::string& units);

}  // namespace holzer
