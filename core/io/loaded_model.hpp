// One entry point for model files of both kinds: a planar file (core/io/model_file.hpp) or a
// 3-D network file (core/io/network_file.hpp, `kind: network`) read as the one engine's
// network, addressed by the parameter names of its own file.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "core/io/model_file.hpp"
#include "core/io/network_file.hpp"
#include "core/network/network.hpp"

namespace holzer {

/// A model read from a file: the network the engine solves (a planar model as its plane network,
/// PlanarModelNetwork) and the parameters the file names (member.L, body.kw, ... of a planar file;
/// the network's NODE.x, MEMBER.EIx, ... of a network file).
class LoadedModel {
 public:
  explicit LoadedModel(Model<double> planar) : model_(std::move(planar)) {}
  explicit LoadedModel(Network<double> network) : model_(std::move(network)) {}

  /// True for a planar file.
  bool planar() const { return std::holds_alternative<Model<double>>(model_); }
  /// The planar model of a planar file (throws std::logic_error for a network file).
  const Model<double>& planar_model() const;

  const std::string& name() const;
  /// The file's unit system as written (never converted).
  const std::string& units() const;

  /// The file's parameter names, in model order.
  std::vector<std::string> ParameterNames() const;
  /// The parameter called name; throws std::invalid_argument naming the known ones if absent.
  double& Parameter(const std::string& name);
  const double& Parameter(const std::string& name) const;
  /// Throws std::invalid_argument on a value out of range (as the file's reader does).
  void Validate() const;

  /// The network the engine solves (a planar model converted: PlanarModelNetwork).
  Network<double> network() const;
  /// The network on Dual with the named file parameters (ParameterNames) seeded as directions
  /// first .. first + names.size() - 1 of n_directions (a planar model is seeded, then
  /// converted: member.L moves the nodes beyond it). Throws std::invalid_argument on an unknown
  /// name.
  Network<Dual> SeededNetwork(const std::vector<std::string>& names, int n_directions,
                              int first_direction = 0) const;
  /// SeededNetwork as a NetworkSeeder for the derivative functions of ad/.
  NetworkSeeder Seeder() const;

 private:
  std::variant<Model<double>, Network<double>> model_;
};

/// Reads the model file at path, of either kind (a top-level `kind: network` makes it a
/// network file). Throws ModelFileError.
LoadedModel LoadAnyModelFile(const std::string& path);

/// Parses YAML text of either kind; source_name names it in errors. Throws ModelFileError.
LoadedModel ParseAnyModel(const std::string& yaml_text, const std::string& source_name);

}  // namespace holzer
