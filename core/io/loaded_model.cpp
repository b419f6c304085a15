#include "core/io/loaded_model.hpp"

#include <stdexcept>

#include "core/network/planar_network.hpp"

namespace holzer {

const Model<double>& LoadedModel::planar_model() const {
  if (!planar()) throw std::logic_error("LoadedModel::planar_model: '" + name() + "' is a network");
  return std::get<Model<double>>(model_);
}

const std::string& LoadedModel::name() const {
  return std::visit([](const auto& m) -> const std::string& { return m.name; }, model_);
}

const std::string& LoadedModel::units() const {
  return std::visit([](const auto& m) -> const std::string& { return m.units; }, model_);
}

std::vector<std::string> LoadedModel::ParameterNames() const {
  return std::visit([](const auto& m) { return m.ParameterNames(); }, model_);
}

double& LoadedModel::Parameter(const std::string& name) {
  return std::visit([&](auto& m) -> double& { return m.Parameter(name); }, model_);
}

const double& LoadedModel::Parameter(const std::string& name) const {
  return std::visit([&](const auto& m) -> const double& { return m.Parameter(name); }, model_);
}

void LoadedModel::Validate() const {
  std::visit([](const auto& m) { m.Validate(); }, model_);
}

Network<double> LoadedModel::network() const {
  if (planar()) return PlanarModelNetwork(std::get<Model<double>>(model_));
  return std::get<Network<double>>(model_);
}

Network<Dual> LoadedModel::SeededNetwork(const std::vector<std::string>& names, int n_directions,
                                         int first_direction) const {
  if (planar())
    return PlanarModelSeeder(std::get<Model<double>>(model_))(names, n_directions, first_direction);
  return SeedParameters(std::get<Network<double>>(model_), names, n_directions, first_direction);
}

NetworkSeeder LoadedModel::Seeder() const {
  return [model = *this](const std::vector<std::string>& names, int n_directions,
                         int first_direction) {
    return model.SeededNetwork(names, n_directions, first_direction);
  };
}

LoadedModel ParseAnyModel(const std::string& yaml_text, const std::string& source_name) {
  if (IsNetworkText(yaml_text)) return LoadedModel(ParseNetwork(yaml_text, source_name));
  return LoadedModel(ParseModel(yaml_text, source_name));
}

LoadedModel LoadAnyModelFile(const std::string& path) {
  return ParseAnyModel(ReadModelText(path), path);
}

}  // namespace holzer
